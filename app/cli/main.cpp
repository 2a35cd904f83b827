// inertialab-cli: the workbench's science from the command line. Each subcommand declares
// its options in its own file (app/cli/<Name>Command.cpp).
#include "app/cli/Commands.h"
#include "core/Error.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace {

int run(int argc, char** argv)
{
    using namespace inertialab::cli;
    CLI::App app{
        "InertiaLab command line: inspect sessions, calibrate nodes, analyse drift, synchronize."};
    app.require_subcommand(1);
    Runner selected;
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
#ifdef INERTIALAB_HAVE_LAB_SCENE
    addRenderVideoCommand(app, selected);
    addExportClipCommand(app, selected);
#endif
    CLI11_PARSE(app, argc, argv);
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
