// The rheo command-line program: subcommands are added by the cmd_*.cpp files.
#include <cstdio>

#include "commands.hpp"
#include "rheo/engine.hpp"

int main(int argc, char** argv) {
  using namespace rheo::cli;
  CLI::App app{"rheo: real-time simulation of rheological soft objects (three-element lattices)", "rheo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rheo 0.1.0");
  int exitCode = kExitOk;
  Context ctx{app, addGroup(app, "paper", "the paper's experiments and figures"), exitCode};

  addRunCommand(ctx);
  addMeshCommands(ctx);
  addBenchCommands(ctx);
  addLiveCommands(ctx);
  addServeCommands(ctx);
  addHardwareCommands(ctx);
  addFixedCommands(ctx);
  addHapticCommands(ctx);
#ifdef RHEO_HAVE_FIT
  addFitCommands(ctx);
#endif

  auto* engines = app.add_subcommand("engines", "list the engines");
  engines->callback([] {
    for (const auto& [name, description] : rheo::engineList()) std::printf("%-10s %s\n", name.c_str(), description.c_str());
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return exitCode;
}
