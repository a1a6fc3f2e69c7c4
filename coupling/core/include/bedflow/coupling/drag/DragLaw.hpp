// bedflow coupling core: fluid-particle drag laws.
//
// Convention (docs/coupling.md): a drag law gives the
// momentum exchange coefficient beta [kg/(m3 s)] such that a particle of
// volume V_p feels
//     F_drag = alpha_f * beta * V_p * (U_f - U_p)             [N]
// and the exchange coefficient per unit mixture volume is
//     K_sl = alpha_f * alpha_p * beta                         [kg/(m3 s)].
// In the dilute limit (alpha_f -> 1) every law here tends to the single-sphere
// drag (1/2) C_D rho_f (pi d^2/4) |U_f - U_p| (U_f - U_p).
//
// Laws are selected by name at run time from DragLawRegistry; adding one is
// one new file in this folder plus one line in DragLawRegistry.cpp.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bedflow::coupling {

//- Local state a drag law needs, all SI
struct DragInput {
    double voidFraction;  //!< alpha_f, gas volume fraction [-], in (0, 1]
    double slipSpeed;     //!< |U_f - U_p| [m/s]
    double diameter;      //!< d_p [m]
    double gasDensity;    //!< rho_f [kg/m3]
    double gasViscosity;  //!< mu_f, dynamic [Pa s]
};

//- Particle Reynolds number rho_f |U_f - U_p| d_p / mu_f (no alpha_f factor)
double particleReynolds(const DragInput& in);

//- Schiller-Naumann single-sphere drag coefficient:
//  C_D = 24/Re (1 + 0.15 Re^0.687) for Re <= 1000, 0.44 above.
double schillerNaumannCd(double reynolds);

class DragLaw {
public:
    virtual ~DragLaw() = default;
    //- Exchange coefficient beta [kg/(m3 s)] (see the file header)
    virtual double beta(const DragInput& in) const = 0;
    //- Name under which the law is registered
    virtual std::string name() const = 0;

    //- Force on one particle along the slip direction [N]:
    //  alpha_f beta V_p |U_f - U_p|
    double forceMagnitude(const DragInput& in) const;
};

//- Run-time selection of drag laws by name
class DragLawRegistry {
public:
    using Creator = std::function<std::unique_ptr<DragLaw>()>;

    //- The registry holding every law of this library
    static const DragLawRegistry& builtIn();

    //- A new law by name; throws std::invalid_argument naming the valid ones
    std::unique_ptr<DragLaw> create(const std::string& name) const;
    std::vector<std::string> names() const;

    void add(const std::string& name, Creator creator);

private:
    std::map<std::string, Creator> creators_;
};

}  // namespace bedflow::coupling
