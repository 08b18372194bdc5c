// `rotcheck study lecture`: the data behind the lecture's interpolation and gimbal-lock
// figures (studies/lecture/). Deterministic, takes a second; no options but --out.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common/study_io.hpp"
#include "staged_output.hpp"
#include "lecture/lecture.hpp"

namespace rotcheck::cli {

void add_study_lecture_command(CLI::App& study, Context& ctx) {
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = study.add_subcommand(
      "lecture",
      "Data for the lecture's figures: Euler-lerp vs SLERP paths and speeds (C2, C20), element-wise matrix "
      "blending (C5), singular values of the Euler-angle Jacobian toward gimbal lock (C3)");
  cmd->add_option("--out", *out, "output folder for lecture.csv, gimbal.csv, lecture.json")->required();
  cmd->callback([out, &ctx] {
    namespace lec = rot_study::lecture;
    const std::string start = rot::studies::utc_now_iso8601();
    const lec::Config config;
    const lec::Result r = lec::run(config);
    StagedOutput staged(*out, "lecture");
    lec::write(r, config, staged.dir(), start);
    staged.commit();
    std::printf("study lecture: %zu lecture rows, %zu gimbal rows in %.2f s, written to %s\n", r.lecture.size(),
                r.gimbal.size(), r.seconds, out->c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli
