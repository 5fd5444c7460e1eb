#pragma once
// --size WxH of imrad view and imrad render: "1600x1000" → width, height (16..16384 each);
// anything else is an InputError naming the option.
#include <string>

namespace imrad {

void parse_size_option(const std::string& text, int& width, int& height);

}  // namespace imrad
