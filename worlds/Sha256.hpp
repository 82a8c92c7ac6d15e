#pragma once
// SHA-256 of a text, as lower-case hex (Nettle's implementation; the same digest sha256sum
// prints). summary.json records the one of the run's scenario.yaml.

#include <string>
#include <string_view>

namespace slungsim {

std::string sha256Hex(std::string_view bytes);

}  // namespace slungsim
