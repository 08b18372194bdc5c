// Shared study I/O: atomic file writes, CSV fields, the provenance for JSON sidecars.
// Every study output is written to a temporary file in the target folder and renamed into
// place, so a reader never sees half a file and an interrupted run never leaves one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace rot::studies {

// Writes `contents` to `path` atomically: a temporary file next to it, flushed, then
// renamed over `path`. Creates the parent folder. Throws std::runtime_error naming the path.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// The whole file; throws std::runtime_error naming the path if it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Splits text into lines (without the newline characters).
std::vector<std::string> split_lines(std::string_view text);

// Splits one CSV line on commas (our CSVs never quote: fields are names and numbers).
std::vector<std::string_view> split_csv_line(std::string_view line);

// One CSV line from fields, joined by commas and ending in '\n'. Throws std::invalid_argument
// if a field would need quoting (a comma, quote or newline), which our tidy files never need.
std::string csv_line(const std::vector<std::string>& fields);

// A double in the shortest form that reads back to the same double (round-trip exact), so
// that a file re-read by `study merge` recomputes exactly the same fits.
std::string format_value(double v);
// Parses a value written by format_value exactly; throws std::invalid_argument otherwise.
double parse_value(std::string_view text);

// Provenance shared by every sidecar: tool, version, git revision (configure time), compiler
// and flags, and the machine (machine_info_json). Deterministic for one build on one machine.
nlohmann::ordered_json build_info_json();

// The machine the study ran on: {"cpu": model name, "logical_cpus": N, "memory_bytes": N}
// from /proc/cpuinfo and /proc/meminfo ("unknown" where unreadable). Provenance only: no
// CSV carries it, so the same seed still gives the same CSV bytes on any machine.
nlohmann::ordered_json machine_info_json();

// The current UTC time as 2026-01-31T12:34:56Z (only for a sidecar's `run` object).
std::string utc_now_iso8601();

}  // namespace rot::studies
