#include "engine/TelemetryReader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/SlungPayload.hpp"

// The run files around telemetry.csv: opening plain files only, summary.json's facts, and the
// quoting of file text in messages (engine/TelemetryReader.hpp).

namespace slungsim {

namespace {

const char* fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

}  // namespace

int openRegularFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then says what it is before
  // anything is read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) throw TelemetryFileError(path + ": no such file");
    throw TelemetryFileError(path + ": cannot open: " + std::strerror(e));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string kind = fileKind(st.st_mode);
    ::close(fd);
    throw TelemetryFileError(path + ": not a regular file (" + kind +
                             "): run files are read from plain files only");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

namespace {

using Json = nlohmann::json;

const Json& key(const Json& j, const std::string& path, const std::string& file) {
  const std::size_t dot = path.rfind('.');
  const std::string name = dot == std::string::npos ? path : path.substr(dot + 1);
  if (!j.is_object() || !j.contains(name)) {
    throw TelemetryFileError(file + ": missing key '" + path +
                             "' (summary.json written by an older slungsim? run the scenario "
                             "again)");
  }
  return j.at(name);
}

double finiteNumber(const Json& j, const std::string& path, const std::string& file) {
  const Json& v = key(j, path, file);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw TelemetryFileError(file + ": key '" + path + "': expected a finite number, got " +
                             echoText(v.dump()));
  }
  return v.get<double>();
}

}  // namespace

std::string echoText(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i == TelemetryReader::kMaxEchoChars) return out + "…";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    }
  }
  return out;
}

std::string readRegularFile(const std::string& path, std::size_t max_bytes) {
  const int fd = openRegularFile(path);
  std::string out;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw TelemetryFileError(path + ": cannot read: " + std::strerror(e));
    }
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
    if (out.size() > max_bytes) {
      ::close(fd);
      throw TelemetryFileError(path + ": larger than " + std::to_string(max_bytes) +
                               " bytes: not a run's file");
    }
  }
  ::close(fd);
  return out;
}

TelemetryRunFacts readRunFacts(const std::string& summary_path) {
  const std::string& file = summary_path;
  Json j;
  try {
    j = Json::parse(readRegularFile(file, kMaxSummaryBytes));
  } catch (const Json::exception& e) {
    throw TelemetryFileError(file + ": not valid JSON (" + e.what() + ")");
  }
  TelemetryRunFacts f;
  f.summary_path = file;
  const Json& status = key(j, "status", file);
  if (!status.is_string()) throw TelemetryFileError(file + ": key 'status': expected a string");
  f.status = status.get<std::string>();
  f.simulated_time_s = finiteNumber(j, "simulated_time_s", file);
  f.log_rate_hz = finiteNumber(key(j, "rates", file), "rates.log_hz", file);
  if (!(f.log_rate_hz > 0.0)) throw TelemetryFileError(file + ": key 'rates.log_hz': expected > 0");
  if (!j.contains("scene")) return f;  // checked by whoever needs the scene (render --from)
  const Json& s = j["scene"];
  if (s.is_object() && s.contains("payload_kind")) {
    const Json& k = s["payload_kind"];
    const std::optional<PayloadKind> kind =
        payloadKindNamed(k.is_string() ? k.get<std::string>() : "");
    if (!kind) {
      throw TelemetryFileError(file + ": key 'scene.payload_kind': expected " +
                               quotedNames(kPayloadKindNames) + ", got " + echoText(k.dump()));
    }
    f.payload_kind = *kind;
  }
  if (f.payload_kind == PayloadKind::Chain) {
    const double n = finiteNumber(s, "scene.payload_links", file);
    if (!(n >= 1.0 && n <= SlungPayload::kMaxChainLinks && n == std::floor(n))) {
      throw TelemetryFileError(file + ": key 'scene.payload_links': expected a whole number 1.." +
                               std::to_string(SlungPayload::kMaxChainLinks) + ", got " +
                               echoText(s["payload_links"].dump()));
    }
    f.payload_links = static_cast<int>(n);
  }
  return f;
}

std::optional<TelemetryRunFacts> runFactsBeside(const std::string& csv_path) {
  const std::filesystem::path summary =
      std::filesystem::path(csv_path).parent_path() / "summary.json";
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(summary, ec))) return std::nullopt;
  return readRunFacts(summary.string());
}

}  // namespace slungsim
