// InputError: the one exception type for bad user input (files, keys, values).
//
// Every message names where the problem is (file and line, or file and key),
// the offending value, and what is allowed, e.g.
//   manifest.csv line 3, column strain_rate: '-350' is not allowed; allowed: a
//   finite number > 0 (1/s)
#pragma once

#include <stdexcept>
#include <string>

namespace bedflow::material {

//- Appended to a refusal that a unit check made: how to accept the input.
inline const std::string unitCheckOverride = " (or --skip-unit-checks if it is right)";

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}

    //- A problem at a line of a text file (line counts from 1; 0 = whole file).
    static InputError atLine(const std::string& file, std::size_t line, const std::string& column,
                             const std::string& value, const std::string& allowed);

    //- A problem with a key of a structured file or a command-line option.
    static InputError atKey(const std::string& where, const std::string& key,
                            const std::string& value, const std::string& allowed);
};

} // namespace bedflow::material
