// granudamp: the command-line front end. Verbs and exit codes follow shared/interface.md
// (app/service/exit_codes.hpp names them). This file holds the command line's frame and the
// error reporting; each verb's options and printing are in app/VERB_verb.cpp, what it does in
// app/service/.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <csignal>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "checkpoint_file.hpp"
#include "exit_codes.hpp"
#include "offscreen_context.hpp"
#include "output_directory.hpp"
#include "trajectory_file.hpp"
#include "verbs.hpp"

namespace {

using namespace granudamp;

// The verb's exit code; what it throws said on stderr, as bad input or as a failure.
int runReportingErrors(const std::function<int()>& verb) {
  try {
    return verb();
  } catch (const CaseError& e) {
    for (const std::string& line : e.problems()) std::cerr << line << "\n";
    return kExitBadInput;
  } catch (const TrajectoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const RenderError& e) {
    std::cerr << "granudamp: rendering failed: " << e.what() << "\n";
    return kExitFailure;
  } catch (const BadInput& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const CheckpointError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // an unstable simulation among them
    std::cerr << "granudamp: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which is reported with
  // the file's name, instead of killing the process with nothing said.
  std::signal(SIGXFSZ, SIG_IGN);
  std::optional<Ranks> ranks;
  try {
    ranks.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "granudamp: " << e.what() << "\n";
    return kExitFailure;
  }
  CLI::App app{"granudamp: DEM simulator of granular impact dampers (Saeki 2002)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", GRANUDAMP_VERSION);
  // In the order --help lists them.
  const std::vector<Verb> verbs{addRunVerb(app),           addValidateVerb(app),
                                addStudyVerb(app, *ranks), addDesignVerb(app, *ranks),
                                addReproduceVerb(app, *ranks), addBenchVerb(app, *ranks),
                                addRenderVerb(app), addPredictVerb(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "granudamp: " << e.what() << "\n" << "run 'granudamp --help' for usage\n";
    return kExitBadInput;
  }
  const auto parsed = std::find_if(verbs.begin(), verbs.end(),
                                   [](const Verb& v) { return v.command->parsed(); });
  if (parsed == verbs.end()) return kExitFailure;
  if (ranks->size() > 1 && !parsed->overRanks) {
    if (ranks->primary()) {
      std::cerr << "granudamp: only 'study' runs over MPI ranks; start '"
                << parsed->command->get_name() << "' without mpirun or srun\n";
    }
    return kExitBadInput;
  }
  return runReportingErrors(parsed->run);
}
