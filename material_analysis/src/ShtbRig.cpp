#include "bedflow/material/ShtbRig.hpp"

#include <fmt/format.h>

#include "JsonInput.hpp"

#include <cmath>

namespace bedflow::material {

namespace {
double activeArms(BridgeType t) { return t == BridgeType::Quarter ? 1.0 : t == BridgeType::Half ? 2.0 : 4.0; }
} // namespace

double Bridge::strain(double volts) const {
    const double r = volts / (gain * excitation); // bridge output / excitation [-]
    if (type == BridgeType::Quarter) return 4.0 * r / (gaugeFactor * (1.0 - 2.0 * r)); // exact quarter bridge
    return 4.0 * r / (activeArms(type) * gaugeFactor);
}

double Bridge::volts(double strain) const {
    const double g = gaugeFactor * strain;
    const double r = type == BridgeType::Quarter ? g / (4.0 + 2.0 * g) : activeArms(type) * g / 4.0;
    return r * gain * excitation;
}

double ShtbRig::barArea() const { return M_PI * diameter * diameter / 4.0; }
double ShtbRig::specimenArea() const { return specimenWidth * specimenThickness; }
double ShtbRig::strikerArea() const {
    const double inner = strikerOuterDiameter - 2.0 * strikerWall;
    return M_PI * (strikerOuterDiameter * strikerOuterDiameter - inner * inner) / 4.0;
}
double ShtbRig::impedance() const { return modulus * barArea() / waveSpeed; } // = rho c A when c = sqrt(E/rho)
std::string ShtbRig::waveSpeedSource() const {
    return waveSpeedGiven ? "wave speed from the rig file" : "wave speed sqrt(E/rho) (not given in the rig file)";
}

ShtbRig::Stations ShtbRig::stations(const std::string& file) const {
    Stations s{nullptr, nullptr, nullptr};
    int input = 0, output = 0;
    for (const auto& g : gauges) {
        if (g.bar == BarSide::Input) {
            ++input;
            if (!s.far || g.distance > s.far->distance) s.far = &g;
            if (!s.near || g.distance < s.near->distance) s.near = &g;
        } else {
            ++output;
            s.output = &g;
        }
    }
    if (input != 2 || output != 1)
        throw InputError(file + ", key 'gauges': " + std::to_string(input) + " input-bar and " +
                         std::to_string(output) +
                         " output-bar gauges are not allowed; allowed: exactly two on the input bar "
                         "(two-point wave separation) and one on the output bar");
    if (!(s.far->distance - s.near->distance > 0))
        throw InputError(file + ", key 'gauges': the two input-bar gauges are both at " +
                         std::to_string(s.far->distance) + " m; allowed: two different distances");
    return s;
}

ShtbRig ShtbRig::read(const std::string& file, bool unitChecks) {
    const nlohmann::json j = detail::JsonInput::load(file);
    const detail::JsonInput root(file, j);
    root.allowOnly({"bar", "striker", "specimen", "gauges", "bridge", "comment"});
    ShtbRig r;
    {
        const detail::JsonInput bar(file, root.at("bar"), "bar");
        bar.allowOnly({"modulus_Pa", "density_kg_per_m3", "diameter_m", "wave_speed_m_per_s", "poisson_ratio",
                       "input_length_m", "output_length_m"});
        r.modulus = bar.number("modulus_Pa", 0.0, "Pa");
        r.density = bar.number("density_kg_per_m3", 0.0, "kg/m^3");
        r.diameter = bar.number("diameter_m", 0.0, "m");
        r.waveSpeedGiven = bar.has("wave_speed_m_per_s");
        r.waveSpeed = r.waveSpeedGiven ? bar.number("wave_speed_m_per_s", 0.0, "m/s") : std::sqrt(r.modulus / r.density);
        r.poissonRatio = bar.number("poisson_ratio", 0.29, 0.0, "-, below 0.5");
        if (r.poissonRatio >= 0.5)
            throw InputError::atKey(file, "bar.poisson_ratio", std::to_string(r.poissonRatio), "0 < nu < 0.5");
        r.inputLength = bar.number("input_length_m", 4.0, 0.0, "m");
        r.outputLength = bar.number("output_length_m", 4.0, 0.0, "m");
    }
    if (root.has("striker")) {
        const detail::JsonInput s(file, root.at("striker"), "striker");
        s.allowOnly({"outer_diameter_m", "wall_m", "length_m"});
        r.strikerOuterDiameter = s.number("outer_diameter_m", 0.0, "m");
        r.strikerWall = s.number("wall_m", 0.0, "m");
        r.strikerLength = s.number("length_m", 0.0, "m");
        if (2 * r.strikerWall >= r.strikerOuterDiameter)
            throw InputError::atKey(file, "striker.wall_m", std::to_string(r.strikerWall),
                                    "a wall thinner than half the outer diameter");
    }
    {
        const detail::JsonInput s(file, root.at("specimen"), "specimen");
        s.allowOnly({"gauge_length_m", "width_m", "thickness_m"});
        r.gaugeLength = s.number("gauge_length_m", 0.0, "m");
        r.specimenWidth = s.number("width_m", 0.0, "m");
        r.specimenThickness = s.number("thickness_m", 0.0, "m");
    }
    // The rig's bridge, then per gauge (its own calibration; unset keys
    // from the rig's bridge).
    auto readBridge = [&file](const detail::JsonInput& b, const std::optional<Bridge>& base) {
        b.allowOnly({"type", "gauge_factor", "gain", "excitation_V"});
        Bridge br = base.value_or(Bridge{});
        const std::string baseType = br.type == BridgeType::Quarter ? "quarter" : br.type == BridgeType::Half ? "half" : "full";
        const std::string t = b.text("type", {"quarter", "half", "full"}, base ? baseType : "half");
        br.type = t == "quarter" ? BridgeType::Quarter : t == "half" ? BridgeType::Half : BridgeType::Full;
        if (base) {
            br.gaugeFactor = b.number("gauge_factor", br.gaugeFactor, 0.0, "-");
            br.gain = b.number("gain", br.gain, 0.0, "-");
            br.excitation = b.number("excitation_V", br.excitation, 0.0, "V");
        } else {
            br.gaugeFactor = b.number("gauge_factor", 0.0, "-");
            br.gain = b.number("gain", 0.0, "-");
            br.excitation = b.number("excitation_V", 0.0, "V");
        }
        (void)file;
        return br;
    };
    if (root.has("bridge")) r.bridge = readBridge(detail::JsonInput(file, root.at("bridge"), "bridge"), std::nullopt);
    const auto& gauges = root.at("gauges");
    if (!gauges.is_array())
        throw InputError::atKey(file, "gauges", gauges.dump(), "a list of {\"name\", \"bar\", \"distance_m\"}");
    for (std::size_t k = 0; k < gauges.size(); ++k) {
        const detail::JsonInput g(file, gauges[k], "gauges[" + std::to_string(k) + "]");
        g.allowOnly({"name", "bar", "distance_m", "bridge"});
        StrainGauge sg;
        const auto& name = g.at("name");
        if (!name.is_string() || name.get<std::string>().empty())
            throw InputError::atKey(file, g.path("name"), name.dump(), "a non-empty record column name");
        sg.name = name.get<std::string>();
        sg.bar = g.text("bar", {"input", "output"}, "") == "input" ? BarSide::Input : BarSide::Output;
        if (!g.has("bar")) throw InputError(file + ": missing key '" + g.path("bar") + "'; allowed: input, output");
        sg.distance = g.number("distance_m", 0.0, "m");
        if (g.has("bridge"))
            sg.bridge = readBridge(detail::JsonInput(file, g.at("bridge"), g.path("bridge")), r.bridge);
        r.gauges.push_back(sg);
    }
    r.stations(file);
    if (unitChecks) r.checkUnits(file);
    return r;
}

void ShtbRig::checkUnits(const std::string& file) const {
    const std::string& skip = unitCheckOverride;
    struct Length {
        std::string key;
        double value, largest;
    };
    std::vector<Length> lengths{{"bar.diameter_m", diameter, 0.2},
                                {"bar.input_length_m", inputLength, 50.0},
                                {"bar.output_length_m", outputLength, 50.0},
                                {"striker.outer_diameter_m", strikerOuterDiameter, 0.5},
                                {"striker.wall_m", strikerWall, 0.1},
                                {"striker.length_m", strikerLength, 20.0},
                                {"specimen.gauge_length_m", gaugeLength, 0.5},
                                {"specimen.width_m", specimenWidth, 0.2},
                                {"specimen.thickness_m", specimenThickness, 0.1}};
    for (const auto& g : gauges) lengths.push_back({"gauges." + g.name + ".distance_m", g.distance, 50.0});
    for (const auto& l : lengths)
        if (l.value > l.largest)
            throw InputError::atKey(file, l.key, fmt::format("{:g}", l.value),
                                    fmt::format("a length in m of at most {:g} m: it looks like millimetres ({:g} m?){}",
                                                l.largest, l.value / 1000, skip));
    if (modulus < 1e9)
        throw InputError::atKey(file, "bar.modulus_Pa", fmt::format("{:g}", modulus),
                                fmt::format("Pa, at least 1e9 for a bar: it looks like {} ({:g} Pa?){}",
                                            modulus < 1e4 ? "GPa" : "MPa", modulus * (modulus < 1e4 ? 1e9 : 1e6), skip));
}

const Bridge* ShtbRig::bridgeFor(const StrainGauge& g) const {
    if (g.bridge) return &*g.bridge;
    return bridge ? &*bridge : nullptr;
}

ShtbRig ShtbRig::study() {
    ShtbRig r;
    r.waveSpeed = 5020.0;
    r.waveSpeedGiven = true;
    r.gauges = {{"gauge_0", BarSide::Input, 1.5, {}}, {"gauge_1", BarSide::Input, 0.5, {}}, {"gauge_2", BarSide::Output, 0.5, {}}};
    return r;
}

} // namespace bedflow::material
