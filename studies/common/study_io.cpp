#include "common/study_io.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

#ifndef ROT_STUDY_VERSION
#define ROT_STUDY_VERSION "unknown"
#endif
#ifndef ROT_STUDY_GIT_REVISION
#define ROT_STUDY_GIT_REVISION "unknown"
#endif
#ifndef ROT_STUDY_BUILD_TYPE
#define ROT_STUDY_BUILD_TYPE "unknown"
#endif
#ifndef ROT_STUDY_CXX_FLAGS
#define ROT_STUDY_CXX_FLAGS ""
#endif
#ifndef ROT_STUDY_COMPILER
#define ROT_STUDY_COMPILER "unknown"
#endif

namespace rot::studies {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  namespace fs = std::filesystem;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create folder " + parent.string() + ": " + ec.message());
  const fs::path tmp = parent / fmt::format(".{}.tmp.{}", path.filename().string(), static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string() + " (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.emplace_back(line);
    start = end + 1;
  }
  return lines;
}

std::vector<std::string_view> split_csv_line(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].find_first_of(",\"\n\r") != std::string::npos)
      throw std::invalid_argument("CSV field needs quoting, which tidy study files never use: '" + fields[i] + "'");
    if (i) out += ',';
    out += fields[i];
  }
  out += '\n';
  return out;
}

std::string format_value(double v) { return fmt::format("{}", v); }

double parse_value(std::string_view text) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw std::invalid_argument("not a number: '" + std::string(text) + "'");
  return v;
}

nlohmann::ordered_json build_info_json() {
  nlohmann::ordered_json j;
  j["tool"] = "rotcheck";
  j["version"] = ROT_STUDY_VERSION;
  j["git_revision"] = ROT_STUDY_GIT_REVISION;
  j["compiler"] = ROT_STUDY_COMPILER;
  j["build_type"] = ROT_STUDY_BUILD_TYPE;
  j["flags"] = ROT_STUDY_CXX_FLAGS;
  j["machine"] = machine_info_json();
  return j;
}

nlohmann::ordered_json machine_info_json() {
  // Linux's /proc: the first "model name" of /proc/cpuinfo, its count of "processor" lines
  // (logical CPUs online), and MemTotal of /proc/meminfo (kB there, bytes here). Fields that
  // cannot be read are "unknown". Constant for one machine, so a sidecar stays the same bytes
  // from run to run; it is provenance, not part of any CSV.
  std::string cpu = "unknown";
  long long cpus = 0, mem_kib = -1;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    if (key == "processor") ++cpus;
    if (key == "model name" && cpu == "unknown") {
      const auto start = line.find_first_not_of(' ', colon + 1);
      if (start != std::string::npos) cpu = line.substr(start);
    }
  }
  std::ifstream mem("/proc/meminfo");
  for (std::string line; std::getline(mem, line);)
    if (line.rfind("MemTotal:", 0) == 0) {
      mem_kib = std::strtoll(line.c_str() + 9, nullptr, 10);
      break;
    }
  nlohmann::ordered_json m;
  m["cpu"] = cpu;
  if (cpus > 0) m["logical_cpus"] = cpus;
  else m["logical_cpus"] = "unknown";
  if (mem_kib > 0) m["memory_bytes"] = mem_kib * 1024;
  else m["memory_bytes"] = "unknown";
  return m;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace rot::studies
