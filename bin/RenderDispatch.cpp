#include "RenderDispatch.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string_view>

namespace slungsim::cli {

bool needsRenderer(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view command = argv[1];
  if (command == "render") return true;
  if (command != "run") return false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    for (const char* option : {"--video", "--width", "--height", "--fps", "--camera", "--aa",
                               "--x264-preset", "--no-hud", "--gl", "--ghost", "--help", "-h"}) {
      const std::string_view o = option;
      if (a == o || (a.size() > o.size() && a.substr(0, o.size()) == o && a[o.size()] == '=')) {
        return true;
      }
    }
  }
  return false;
}

void execRenderer(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path renderer = self.parent_path() / "slungsim-render";
  if (!ec) ::execv(renderer.c_str(), argv);
  std::cerr << "error: rendering runs " << renderer.string() << ", which could not be started ("
            << std::strerror(errno)
            << "); build it with `scripts/setup.sh --all` or `cmake --build build --target "
               "slungsim-render`\n";
}

}  // namespace slungsim::cli
