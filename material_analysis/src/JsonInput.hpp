// JsonInput (internal): strict reading of small JSON input files. Unknown keys
// are errors (a typo must not be swallowed); every message names the file,
// the key, the value and what is allowed.
#pragma once

#include "bedflow/material/InputError.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <string>

namespace bedflow::material::detail {

class JsonInput {
public:
    JsonInput(const std::string& file, const nlohmann::json& object, std::string prefix = "")
        : file_(file), object_(object), prefix_(std::move(prefix)) {
        if (!object_.is_object())
            throw InputError(file_ + (prefix_.empty() ? "" : ", key '" + prefix_ + "'") +
                             ": expected a JSON object {...}");
    }

    static nlohmann::json load(const std::string& file) {
        std::ifstream in(file);
        if (!in) throw InputError(file + ": cannot open the file for reading (does it exist?)");
        try {
            return nlohmann::json::parse(in);
        } catch (const nlohmann::json::parse_error& e) {
            throw InputError(file + ": not valid JSON (" + std::string(e.what()) +
                             "); allowed: a JSON object of keys and values");
        }
    }

    //- Throw if a key is not in `allowed`.
    void allowOnly(const std::set<std::string>& allowed) const {
        for (const auto& item : object_.items())
            if (!allowed.count(item.key())) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                throw InputError::atKey(file_, path(item.key()), item.value().dump(),
                                        "no such key; valid keys are: " + list);
            }
    }

    bool has(const std::string& key) const { return object_.contains(key); }

    double number(const std::string& key, double minExclusive = -HUGE_VAL,
                  const std::string& unit = "") const {
        if (!object_.contains(key))
            throw InputError(file_ + ": missing key '" + path(key) + "'; allowed: a number" +
                             (unit.empty() ? "" : " (" + unit + ")"));
        return numberValue(key, minExclusive, unit);
    }

    double number(const std::string& key, double fallback, double minExclusive,
                  const std::string& unit) const {
        return object_.contains(key) ? numberValue(key, minExclusive, unit) : fallback;
    }

    std::string text(const std::string& key, const std::set<std::string>& allowed,
                     const std::string& fallback) const {
        if (!object_.contains(key)) return fallback;
        const auto& v = object_.at(key);
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        if (!v.is_string() || !allowed.count(v.get<std::string>()))
            throw InputError::atKey(file_, path(key), v.dump(), "one of " + list);
        return v.get<std::string>();
    }

    const nlohmann::json& at(const std::string& key) const {
        if (!object_.contains(key))
            throw InputError(file_ + ": missing key '" + path(key) + "'");
        return object_.at(key);
    }
    std::string path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
    const std::string& file() const { return file_; }

private:
    double numberValue(const std::string& key, double minExclusive, const std::string& unit) const {
        const auto& v = object_.at(key);
        const std::string allowed = "a finite number" +
                                    (minExclusive > -HUGE_VAL ? " > " + fmtNumber(minExclusive) : "") +
                                    (unit.empty() ? "" : " (" + unit + ")");
        if (!v.is_number()) throw InputError::atKey(file_, path(key), v.dump(), allowed);
        const double d = v.get<double>();
        if (!std::isfinite(d) || !(d > minExclusive))
            throw InputError::atKey(file_, path(key), v.dump(), allowed);
        return d;
    }
    static std::string fmtNumber(double d) {
        std::string s = std::to_string(d);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    }

    std::string file_;
    const nlohmann::json& object_;
    std::string prefix_;
};

} // namespace bedflow::material::detail
