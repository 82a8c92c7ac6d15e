#include "engine/WindProbe.hpp"

#include <stdexcept>

namespace slungsim {

WindProbe::WindProbe(std::shared_ptr<const WindField> wind) : wind_(std::move(wind)) {
  if (!wind_) throw std::invalid_argument("WindProbe: wind must not be null");
}

}  // namespace slungsim
