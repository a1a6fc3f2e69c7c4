// material-analysis: tensile and split Hopkinson tensile bar data reduction,
// Johnson-Cook fitting, fracture-surface dimples and synthetic test records.
#include "Commands.hpp"

#include "bedflow/material/InputError.hpp"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"material-analysis: tensile / SHTB data reduction and Johnson-Cook fitting "
                 "(bedflow)"};
    app.require_subcommand(1);
    app.failure_message(CLI::FailureMessage::help);
    namespace cli = bedflow::material::cli;
    cli::addShtb(app);
    cli::addShtbBatch(app);
    cli::addTensile(app);
    cli::addSensitivity(app);
    cli::addJcFit(app);
    cli::addFracture(app);
    cli::addDimples(app);
    cli::addSynth(app);
    try {
        app.parse(argc, argv);
        cli::commitOutputs();
        return cli::exitCode();
    } catch (const CLI::ParseError& e) {
        cli::discardOutputs();
        return app.exit(e);
    } catch (const bedflow::material::InputError& e) {
        cli::discardOutputs();
        std::cerr << "material-analysis: error: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        cli::discardOutputs();
        std::cerr << "material-analysis: error: " << e.what() << '\n';
        return 3;
    }
    return 0;
}
