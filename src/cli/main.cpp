// rotcheck: the command-line tool.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"rotcheck: a reference library for 3D rotations and the machinery that proves it right"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
