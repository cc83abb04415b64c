// shadecheck: render a scene with a rasterizer and a ray tracer, compare, explain, gate.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/compare_command.h"
#include "cli/exit_codes.h"
#include "cli/huge_pages.h"
#include "cli/info_command.h"
#include "cli/mutate_command.h"
#include "cli/render_command.h"
#include "cli/report_command.h"
#include "cli/sweep_command.h"
#include "cli/verify_command.h"
#include "image/image_error.h"
#include "image/provenance.h"
#include "raster/user_program.h"
#include "scenes/scene_error.h"
#include "verify/memory_budget.h"

using namespace shadecheck;

int main(int argc, char** argv) {
    cli::restartOnHugePagesIfUseful(argc, argv);  // before anything is allocated or read
    CLI::App app{"shadecheck: renders one scene with OpenGL and with a ray tracer, evaluating the same\n"
                 "Blinn-Phong formulas, then measures, explains and gates the difference.\n"
                 "Exit codes: 0 pass, 1 warn, 2 fail, 3 images not comparable, 4 input error, 5 internal error.\n"
                 "verify, report and mutate over many scenes run every scene that can be read and exit with the\n"
                 "worst: 4 when any scene could not be read, even if others failed (the run is incomplete); their\n"
                 "reports are written all the same, a case per unread scene and mode with verdict 'error'.\n"
                 "Every output path is checked before any work; a command that stops writes none of its outputs."};
    const image::Provenance& build = image::buildProvenance();
    app.set_version_flag("--version", "shadecheck " + *build.find("shadecheck.version") + " (commit " +
                                          *build.find("shadecheck.commit") + ")");
    app.require_subcommand(1);
    int exitCode = cli::exitInternalError;
    cli::addInfoCommand(app, exitCode);
    cli::addRenderCommand(app, exitCode);
    cli::addCompareCommand(app, exitCode);
    cli::addVerifyCommand(app, exitCode);
    cli::addMutateCommand(app, exitCode);
    cli::addSweepCommand(app, exitCode);
    cli::addReportCommand(app, exitCode);

    // User errors are caught once, here: one line on stderr and the documented code.
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        int code = app.exit(error);  // prints help, version or the usage error
        return code == 0 ? cli::exitPass : cli::exitInputError;
    } catch (const scenes::SceneError& error) {
        // file:line:col: message, as compilers print it, so editors can jump there.
        std::cerr << error.what() << "\n";
        return cli::exitInputError;
    } catch (const verify::MemoryBudgetError& error) {  // refused before any work
        std::cerr << error.what() << "\n";
        return cli::exitInputError;
    } catch (const raster::UserShaderError& error) {  // a user's shader (--shader): file:line: message
        std::cerr << error.what() << "\n";
        return cli::exitInputError;
    } catch (const image::FileError& error) {  // an image, or any other file, unreadable or unwritable
        std::cerr << error.what() << "\n";
        return cli::exitInputError;
    } catch (const std::exception& error) {
        std::cerr << "shadecheck: internal error: " << error.what() << "\n";
        return cli::exitInternalError;
    }
    return exitCode;
}
