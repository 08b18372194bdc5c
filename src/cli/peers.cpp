// rotcheck peers [--out DIR] [--json] [--cases N] [--seed S]
//
// The adapter laws (properties/rot_check) over the peers — rot itself, Eigen and glm, each
// in double and float — and the differential comparison of the three on the same inputs.
// Runs the built property executable rot_peers --json as a subprocess (so that rotcheck
// never compiles RapidCheck, the MPFR oracle, Eigen or glm), prints for each peer which
// laws hold and which fail, with the shrunk counterexample of each failure and the peer's
// version, and with --out writes DIR/peers.json (API.md "peers.json (by peers)"), atomically.
// A peer failing a law is a finding, not an error: the exit status is 0 unless the run
// itself fails; it is 1 when a peer's verdict differs from what the project's tests assert
// (the peer's behaviour changed).
// --ecosystem adds the ecosystem peers (Bullet, tf2, Assimp, OSG, OGRE, Irrlicht, KDL, Ceres,
// Boost.QVM; properties/peers/README.md) from rot_peers_ecosystem --json, when this build has
// them (ROT_ECOSYSTEM_PEERS, make peers) or ROT_PEERS_ECOSYSTEM_EXES names them (':'-separated);
// their double types' differential rows against rot are appended, and the libraries this
// build lacks are listed under "not_installed" with their apt line.
#include <fmt/format.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "subprocess.hpp"

#ifndef ROT_PEERS_EXE
#define ROT_PEERS_EXE ""
#endif
#ifndef ROT_PEERS_ECOSYSTEM_EXES
#define ROT_PEERS_ECOSYSTEM_EXES ""
#endif

namespace rotcheck::cli {
namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

void print_text(const nlohmann::json& j) {
  for (const auto& p : j["peers"]) {
    std::vector<std::string> holds;
    fmt::print("{} {} ({} {})\n", p["peer"].get<std::string>(), p["version"].get<std::string>(), p["type"].get<std::string>(),
               p["scalar"].get<std::string>());
    for (const auto& r : p["properties"]) {
      const std::string v = r["verdict"], name = r["property"];
      if (v == "holds") {
        holds.push_back(name);
      } else if (v == "not-declared") {
        fmt::print("  not declared: {}\n", name);
      } else {
        fmt::print("  FAILS  {}  (after {} cases{})\n    {}\n", name, r["cases"].get<int>(),
                   r["expected"] == "fails" ? ", a known finding" : ", NOT expected", r["failure"].get<std::string>());
        if (r.contains("error_eps") && r["error_eps"].is_number())
          fmt::print("    error against the MPFR oracle: {:.4g} eps (bound {:.4g} eps)\n", r["error_eps"].get<double>(),
                     r["bound_eps"].get<double>());
        else if (r.contains("check"))
          fmt::print("    an exact check (no rounding bound)\n");
        if (r.contains("classification"))
          fmt::print("    {}{}\n", r["classification"].get<std::string>(),
                     r.value("source", std::string()).empty() ? "" : " (" + r["source"].get<std::string>() + ")");
        std::string ce = r["counterexample"];
        while (!ce.empty() && ce.back() == '\n') ce.pop_back();
        for (std::size_t a = 0, b; a < ce.size(); a = b + 1) {
          b = ce.find('\n', a);
          if (b == std::string::npos) b = ce.size();
          fmt::print("    counterexample: {}\n", ce.substr(a, b - a));
        }
      }
    }
    fmt::print("  holds ({}):", holds.size());
    for (const auto& h : holds) fmt::print(" {}", h);
    fmt::print("\n");
    if (p.contains("hints"))
      for (const auto& h : p["hints"]) fmt::print("  hint: {}\n", h.get<std::string>());
  }
  if (j.contains("not_installed"))
    for (const auto& n : j["not_installed"])
      fmt::print("{}: not installed ({})\n", n["peer"].get<std::string>(), n["install"].get<std::string>());
  fmt::print("\ndifferential (same inputs through rot and the peer; errors vs MPFR in units of eps)\n"
             "  agree: rot and the peer within twice rot's error bound of each other; cover: they differ, but agree once\n"
             "  the peer's quaternion is negated (q and -q are one rotation: the double cover); conv: they differ by a\n"
             "  convention the peer states (Euler angle ranges, say); inacc: none of these, an inaccuracy, which MPFR then\n"
             "  judges: peer closer = how many of them the peer was nearer the exact result; rot/peer max u: each side's\n"
             "  largest error over all the inputs\n");
  fmt::print("{:<14} {:<6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>12} {:>12} {:>12}\n", "operation", "peer", "inputs", "agree", "cover",
             "conv", "inacc", "peer closer", "rot max u", "peer max u");
  for (const auto& r : j["differential"])
    fmt::print("{:<14} {:<6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>12} {:>12.3g} {:>12.3g}\n", r["operation"].get<std::string>(),
               r["peer"].get<std::string>(), r["inputs"].get<long>(), r["agree"].get<long>(), r["double_cover"].get<long>(),
               r["convention"].get<long>(), r["inaccuracy"].get<long>(), r["peer_closer"].get<long>(), r["rot_max_u"].get<double>(),
               r["peer_max_u"].get<double>());
}

}  // namespace

void add_peers_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::string out;
    bool json = false;
    bool ecosystem = false;
    int cases = 0;
    unsigned long long seed = 20260001ULL;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("peers", "Run the property suite against Eigen and glm (and rot): which laws hold, which fail, with shrunk counterexamples");
  cmd->add_option("--out", opt->out, "write DIR/peers.json (the report's input folder)")
      ->default_str("(none: the text on standard output only)");
  cmd->add_flag("--json", opt->json, "print peers.json instead of the text summary");
  cmd->add_flag("--ecosystem", opt->ecosystem,
                "also the ecosystem peers (Bullet, tf2, Assimp, OSG, OGRE, Irrlicht, KDL, Ceres, Boost.QVM): a build with "
                "ROT_ECOSYSTEM_PEERS=ON (make peers), or ROT_PEERS_ECOSYSTEM_EXES");
  cmd->add_option("--cases", opt->cases, "RapidCheck cases per law (RC_PARAMS max_success)")
      ->default_str("100")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", opt->seed, "RapidCheck seed (the one the tests use)")->capture_default_str();
  cmd->callback([opt, &ctx] {
    std::string exe = ROT_PEERS_EXE;
    if (const char* e = std::getenv("ROT_PEERS_EXE")) exe = e;
    if (exe.empty() || access(exe.c_str(), X_OK) != 0)
      throw std::runtime_error("peers: the peer property executable '" + exe +
                               "' is not built: cmake --build BUILD --target rot_peers (or set ROT_PEERS_EXE)");
    std::string rc = "seed=" + std::to_string(opt->seed);
    if (opt->cases > 0) rc += " max_success=" + std::to_string(opt->cases);
    const std::string start = utc_now();
    const auto t0 = std::chrono::steady_clock::now();
    int status = 0;
    const std::string out = capture_output({exe, "--json"}, rc, Stderr::discard, "peers", status);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("peers: '" + exe + " --json' failed (status " + std::to_string(status) + ")");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(out);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(std::string("peers: '") + exe + " --json' printed no valid JSON: " + e.what());
    }
    j["not_installed"] = nlohmann::json::array();
    if (opt->ecosystem) {
      std::string list = ROT_PEERS_ECOSYSTEM_EXES;
      if (const char* e = std::getenv("ROT_PEERS_ECOSYSTEM_EXES")) list = e;
      if (list.empty())
        throw std::runtime_error("peers: --ecosystem, but this build has no ecosystem peers: configure with -DROT_ECOSYSTEM_PEERS=ON "
                                 "(make peers) or set ROT_PEERS_ECOSYSTEM_EXES");
      for (std::size_t a = 0, b; a <= list.size(); a = b + 1) {
        b = list.find(':', a);
        if (b == std::string::npos) b = list.size();
        const std::string eco = list.substr(a, b - a);
        if (eco.empty()) continue;
        if (access(eco.c_str(), X_OK) != 0)
          throw std::runtime_error("peers: the ecosystem executable '" + eco + "' is not built: cmake --build BUILD --target rot_ecosystem_peers");
        int st = 0;
        const std::string eo = capture_output({eco, "--json"}, rc, Stderr::discard, "peers", st);
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
          throw std::runtime_error("peers: '" + eco + " --json' failed (status " + std::to_string(st) + ")");
        try {
          const nlohmann::json e = nlohmann::json::parse(eo);  // named: a temporary's member would dangle in the loop
          for (const auto& p : e.at("peers")) j["peers"].push_back(p);
          if (e.contains("differential"))
            for (const auto& d : e["differential"]) j["differential"].push_back(d);
          if (e.contains("not_installed"))
            for (const auto& n : e["not_installed"]) j["not_installed"].push_back(n);
        } catch (const nlohmann::json::exception& e) {
          throw std::runtime_error("peers: '" + eco + " --json' printed no valid JSON: " + e.what());
        }
      }
    }
    nlohmann::json doc{{"tool", "rotcheck peers"}, {"tool_version", "0.1.0"}, {"git", j.value("git", "unknown")},
                       {"seed", opt->seed},      {"cases", opt->cases > 0 ? opt->cases : 100},
                       {"start_time", start},
                       {"run_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
                       {"peers", j["peers"]},    {"not_installed", j["not_installed"]},
                       {"differential", j["differential"]}};
    bool changed = false;
    for (const auto& p : doc["peers"])
      for (const auto& r : p["properties"]) changed = changed || r["verdict"] != r["expected"];
    if (!opt->out.empty()) {
      fs::create_directories(opt->out);
      const fs::path dst = fs::path(opt->out) / "peers.json", tmp = fs::path(opt->out) / "peers.json.tmp";
      {
        std::ofstream f(tmp);
        f << doc.dump(1) << "\n";
        if (!f) throw std::runtime_error("peers: cannot write " + tmp.string());
      }
      fs::rename(tmp, dst);
    }
    if (opt->json) fmt::print("{}\n", doc.dump(1));
    else print_text(doc);
    if (!opt->out.empty() && !opt->json) fmt::print("\nwritten: {}\n", (fs::path(opt->out) / "peers.json").string());
    if (changed) {
      std::fprintf(stderr, "rotcheck peers: a peer's verdict differs from what the tests assert (see 'expected' in peers.json)\n");
      ctx.exit_code = 1;
    }
  });
}

}  // namespace rotcheck::cli
