#pragma once
// Base64 (RFC 4648, with padding): how a video is embedded in a report page as a data: URL.

#include <string>
#include <string_view>

namespace slungsim {

std::string base64Encode(std::string_view bytes);

}  // namespace slungsim
