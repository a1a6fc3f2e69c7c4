#include "Commands.hpp"
namespace bedflow::material::cli {
void addSensitivity(CLI::App&) {}
void addDimples(CLI::App&) {}
}
