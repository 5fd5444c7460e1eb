#pragma once
// Where the sun is: solar altitude and azimuth from latitude, longitude, the local UTC offset and
// a local civil date and time (SPEC.md §2 "sky", sun by position).
#include <string>

#include "solver/photometry/sky_spec.hpp"

namespace imrad {

struct LocalDateTime {
  int year = 2000, month = 1, day = 1, hour = 0, minute = 0;
};

// "YYYY-MM-DDTHH:MM" (month 01..12, a day that exists in that month, 00:00..23:59);
// throws std::invalid_argument naming what is wrong otherwise.
LocalDateTime parse_local_datetime(const std::string& text);

// Julian day (Meeus, Astronomical Algorithms ch. 7) of a Gregorian date at `hour_ut` hours
// universal time (any real value; it may run into the next or previous day).
double julian_day(int year, int month, int day, double hour_ut);

struct SolarEphemeris {
  double declination_deg = 0.0;       // apparent declination
  double equation_of_time_min = 0.0;  // apparent minus mean solar time
};

// The sun's apparent declination and the equation of time at a Julian day (UT taken as TT).
SolarEphemeris solar_ephemeris(double julian_day_ut);

struct SolarAngles {
  double altitude_deg = 0.0;  // apparent (refraction-corrected) altitude above the horizon
  double azimuth_deg = 0.0;   // clockwise from north (+y) towards east (+x), [0, 360)
};

// longitude_deg east positive; utc_offset_h = local time − UTC (e.g. +2 for CEST).
SolarAngles sun_position(double latitude_deg, double longitude_deg, double utc_offset_h,
                         const std::string& local_datetime);
// The same for a SunSpec given by position (latitude, longitude, utc_offset_h, datetime).
SolarAngles sun_position(const SunSpec& sun);

}  // namespace imrad
