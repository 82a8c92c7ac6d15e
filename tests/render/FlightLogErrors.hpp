#pragma once
// Reading a run folder back in the FlightLog tests: the error it gives, and the words it must
// name.
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "render/FlightLog.hpp"

namespace slungsim::test {

/// The message of the FlightLogError that opening `dir` throws ("" if none).
inline std::string openError(const std::filesystem::path& dir) {
  try {
    FlightLog log(dir.string());
  } catch (const FlightLogError& e) {
    return e.what();
  }
  return "";
}

inline void expectMentions(const std::string& message, std::initializer_list<const char*> words) {
  EXPECT_FALSE(message.empty()) << "no error";
  for (const char* w : words) EXPECT_NE(message.find(w), std::string::npos) << w << ": " << message;
}

}  // namespace slungsim::test
