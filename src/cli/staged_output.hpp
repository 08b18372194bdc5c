// A study's outputs replace the previous ones only when the study has finished: it writes into
// a staging folder inside OUT (same file system, so each move is a rename), and commit() moves
// every file it wrote into OUT, replacing the old one. Interrupted or failed, the previous
// complete results stay untouched and the partial ones are kept beside them in
// OUT/partial-<study>-<UTC time>/, with a file INTERRUPTED that says so.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/study_io.hpp"

namespace rotcheck::cli {

class StagedOutput {
 public:
  StagedOutput(std::filesystem::path out, std::string study) : out_(std::move(out)), study_(std::move(study)) {
    std::filesystem::create_directories(out_);
    staging_ = out_ / (".staging-" + study_ + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(staging_);
    std::filesystem::create_directories(staging_);
  }
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput() {
    if (open_) {
      try {
        keep_partial("the study stopped with an error");
      } catch (...) {
      }
    }
  }

  const std::filesystem::path& dir() const { return staging_; }

  // The study finished: its files replace those of OUT.
  void commit() {
    for (const auto& e : std::filesystem::directory_iterator(staging_))
      std::filesystem::rename(e.path(), out_ / e.path().filename());
    std::filesystem::remove(staging_);
    open_ = false;
  }

  // The study was interrupted: OUT keeps its previous outputs; the partial ones are kept in
  // OUT/partial-<study>-<time>/, which is returned.
  std::filesystem::path keep_partial(const std::string& why) {
    std::string stamp = rot::studies::utc_now_iso8601();
    for (auto& c : stamp)
      if (c == ':') c = '-';
    const std::filesystem::path dest = out_ / ("partial-" + study_ + "-" + stamp);
    std::ofstream(staging_ / "INTERRUPTED") << "rotcheck study " << study_ << ": " << why
                                            << "; these outputs are partial. The complete results of the previous run, if any, are in "
                                            << out_.string() << ".\n";
    std::filesystem::remove_all(dest);
    std::filesystem::rename(staging_, dest);
    open_ = false;
    return dest;
  }

 private:
  std::filesystem::path out_, staging_;
  std::string study_;
  bool open_ = true;
};

}  // namespace rotcheck::cli
