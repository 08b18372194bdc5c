// Runs a built executable as a child process and returns what it printed on stdout: used by
// `rotcheck prove` (the property executables under a gtest filter) and `rotcheck peers`
// (rot_peers --json), so that rotcheck never compiles RapidCheck, the oracle or the peers.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotcheck::cli {

enum class Stderr { merge, discard };  // into the captured output, or to /dev/null

// argv[0] is the executable's path. A non-empty rc_params is set as RC_PARAMS in the child.
// status receives waitpid's status. Throws std::runtime_error (prefixed with `who`) when the
// pipe or the fork fails; a failed exec exits the child with 127.
inline std::string capture_output(const std::vector<std::string>& argv, const std::string& rc_params, Stderr err,
                                  const char* who, int& status) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error(std::string(who) + ": pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string(who) + ": fork failed");
  if (pid == 0) {
    dup2(fd[1], 1);
    if (err == Stderr::merge) {
      dup2(fd[1], 2);
    } else if (const int devnull = open("/dev/null", O_WRONLY); devnull >= 0) {
      dup2(devnull, 2);
    }
    close(fd[0]);
    close(fd[1]);
    if (!rc_params.empty()) setenv("RC_PARAMS", rc_params.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::perror("exec");
    _exit(127);
  }
  close(fd[1]);
  std::string out;
  char buf[65536];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(n));
  close(fd[0]);
  waitpid(pid, &status, 0);
  return out;
}

}  // namespace rotcheck::cli
