#include "bedflow/material/InputError.hpp"

namespace bedflow::material {

InputError InputError::atLine(const std::string& file, std::size_t line, const std::string& column,
                              const std::string& value, const std::string& allowed) {
    std::string where = file;
    if (line > 0) where += " line " + std::to_string(line);
    if (!column.empty()) where += ", column " + column;
    return InputError(where + ": '" + value + "' is not allowed; allowed: " + allowed);
}

InputError InputError::atKey(const std::string& where, const std::string& key,
                             const std::string& value, const std::string& allowed) {
    return InputError(where + ", key '" + key + "': '" + value + "' is not allowed; allowed: " +
                      allowed);
}

} // namespace bedflow::material
