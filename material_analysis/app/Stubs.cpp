#include "Commands.hpp"
namespace bedflow::material::cli {
void addShtb(CLI::App&) {}
void addSensitivity(CLI::App&) {}
void addDimples(CLI::App&) {}
void addShtbSynth(CLI::App&) {}
}
