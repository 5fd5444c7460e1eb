#include "apps/size_option.hpp"

#include <cerrno>
#include <cstdlib>

#include "io/input_error.hpp"

namespace imrad {

void parse_size_option(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  const auto number = [&](const std::string& part) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end != '\0' || errno == ERANGE || value < 16 || value > 16384) {
      throw InputError("--size '" + text + "': expected WxH, each 16..16384 pixels");
    }
    return static_cast<int>(value);
  };
  if (x == std::string::npos) throw InputError("--size '" + text + "': expected WxH");
  width = number(text.substr(0, x));
  height = number(text.substr(x + 1));
}

}  // namespace imrad
