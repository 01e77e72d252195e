// The autograsp command line. Subcommands are added as modules land.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"autograsp: autonomous vision-guided grasping"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
