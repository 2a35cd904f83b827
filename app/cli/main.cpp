// inertialab-cli: the workbench's science from the command line. Each subcommand declares
// its options in its own file (app/cli/<Name>Command.cpp).
#include "app/cli/Commands.h"
#include "core/Error.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

namespace {

int run(int argc, char** argv)
{
    using namespace inertialab::cli;
    CLI::App app{
        "InertiaLab command line: inspect sessions, calibrate nodes, analyse drift, synchronize."};
    app.require_subcommand(1);
    Runner selected;
    addNewSessionCommand(app, selected);
    addInspectCommand(app, selected);
    addCalibrateCommand(app, selected);
    addDriftCommand(app, selected);
    addSimulateCommand(app, selected);
    addSimulateDriftCommand(app, selected);
    addAnnotationsCommand(app, selected);
    addNearFallsCommand(app, selected);
    addSyncCommand(app, selected);
    addBenchmarkCommand(app, selected);
    addEvaluateCommand(app, selected);
    addExportCommand(app, selected);
#ifdef INERTIALAB_HAVE_LAB_SCENE
    addRenderVideoCommand(app, selected);
    addExportClipCommand(app, selected);
#endif
    if (argc > 1 && argv[1][0] != '-') {
        // CLI11 would only say that a subcommand is required.
        std::string known;
        bool found = false;
        for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) {
            found = found || c->get_name() == argv[1];
            known += (known.empty() ? "" : ", ") + c->get_name();
        }
        if (!found) {
            std::cerr << "error: there is no command \"" << argv[1] << "\"; the commands are "
                      << known << ".\nRun with --help for more information.\n";
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {
            return app.exit(e); // --help: printed, exit 0
        }
        // A usage error: the documented status 2 and the one error format (docs/cli.md).
        std::cerr << "error: " << e.what() << "\nRun with --help for more information.\n";
        return 2;
    }
    if (!selected) {
        return 2;
    }
    try {
        return selected();
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
}

} // namespace

int main(int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    } catch (...) {
        std::cerr << "error: an unexpected failure stopped inertialab-cli.\n";
        return 1;
    }
}
