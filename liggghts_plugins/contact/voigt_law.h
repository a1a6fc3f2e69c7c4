// Linear spring-dashpot (Voigt) normal contact law of the study, as pure
// functions with no LIGGGHTS dependency, so that they can be tested alone.
//
//   F_n = K u + eta du/dt                (u overlap > 0, du/dt > 0 approaching)
//   eta = 2 zeta sqrt(m* K),   zeta = -ln e / sqrt(pi^2 + ln^2 e)
//   m*  = m_i m_j / (m_i + m_j)  (m* = m_i against a wall or a frozen partner)
//
// With tension allowed (the default) the law returns exactly e and the
// contact lasts t_c = pi / omega_d, omega_d = sqrt(K/m* - (eta/2m*)^2).
// With the no-tension option the force is clipped at zero; the particles then
// separate when K u + eta du/dt first reaches zero, earlier than pi/omega_d,
// and the restitution is higher than e (Schwager & Poeschel, Phys. Rev. E 75,
// 051304 (2007), eq. 11 ff.).
//
// | symbol | meaning                          | unit |
// |--------|----------------------------------|------|
// | K      | normal spring constant (kn)      | N/m  |
// | e      | coefficient of restitution       | -    |
// | m*     | effective mass                   | kg   |
// | eta    | normal damping coefficient       | N s/m|
// | zeta   | damping ratio eta / (2 sqrt(m*K))| -    |
#ifndef BEDFLOW_CONTACT_VOIGT_LAW_H
#define BEDFLOW_CONTACT_VOIGT_LAW_H

#include <cmath>

namespace bedflow
{
namespace contact
{

//- Damping ratio zeta that gives restitution e (0 < e <= 1) with tension.
inline double voigtDampingRatio(double restitution)
{
    const double logE = std::log(restitution);
    return -logE / std::sqrt(M_PI * M_PI + logE * logE);
}

//- Normal damping coefficient eta [N s/m] from K [N/m], e and m* [kg].
inline double voigtDampingCoefficient(double stiffness, double restitution, double effectiveMass)
{
    return 2.0 * voigtDampingRatio(restitution) * std::sqrt(effectiveMass * stiffness);
}

//- The normal force of one contact, split into its parts [N].
struct VoigtNormalForce
{
    double elastic;  //- K u, repulsive when positive
    double damping;  //- eta du/dt
    double total;    //- elastic + damping, clipped at 0 without tension
};

//- Normal force for overlap u [m] and approach speed du/dt [m/s] (> 0 when
//  the surfaces move towards each other).
inline VoigtNormalForce voigtNormalForce(double stiffness, double dampingCoefficient,
                                         double overlap, double approachSpeed,
                                         bool allowTension)
{
    VoigtNormalForce f;
    f.elastic = stiffness * overlap;
    f.damping = dampingCoefficient * approachSpeed;
    f.total = f.elastic + f.damping;
    if (!allowTension && f.total < 0.0)
    {
        f.total = 0.0;
    }
    return f;
}

//- Undamped and damped angular frequencies [1/s] of the contact oscillator.
struct VoigtOscillator
{
    double omega0;  //- sqrt(K/m*)
    double zeta;    //- damping ratio
    double omegaD;  //- omega0 sqrt(1 - zeta^2)
};

inline VoigtOscillator voigtOscillator(double stiffness, double restitution, double effectiveMass)
{
    VoigtOscillator o;
    o.omega0 = std::sqrt(stiffness / effectiveMass);
    o.zeta = voigtDampingRatio(restitution);
    o.omegaD = o.omega0 * std::sqrt(1.0 - o.zeta * o.zeta);
    return o;
}

//- Contact duration [s] with tension allowed: pi / omega_d.
inline double voigtContactDuration(double stiffness, double restitution, double effectiveMass)
{
    return M_PI / voigtOscillator(stiffness, restitution, effectiveMass).omegaD;
}

//- Exact outcome of one impact without tension: the time the force first
//  reaches zero (contact ends there), and the restitution it gives.
struct NoTensionImpact
{
    double duration;     //- [s] time from first touch to zero force
    double restitution;  //- rebound speed / impact speed
};

inline NoTensionImpact voigtNoTensionImpact(double stiffness, double restitution, double effectiveMass)
{
    const VoigtOscillator o = voigtOscillator(stiffness, restitution, effectiveMass);
    // u(t) = (v0/omega_d) exp(-zeta omega0 t) sin(omega_d t); K u + eta u' = 0
    // at tan(omega_d t) = -2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2), second quadrant.
    const double z = o.zeta;
    const double phase = M_PI - std::atan2(2.0 * z * std::sqrt(1.0 - z * z), 1.0 - 2.0 * z * z);
    NoTensionImpact r;
    r.duration = phase / o.omegaD;
    const double decay = std::exp(-z * o.omega0 * r.duration);
    r.restitution = decay * std::fabs(std::cos(phase) - z / std::sqrt(1.0 - z * z) * std::sin(phase));
    return r;
}

//- Contact duration [s] of the impact, for the chosen tension mode.
inline double voigtImpactDuration(double stiffness, double restitution, double effectiveMass,
                                  bool allowTension)
{
    return allowTension ? voigtContactDuration(stiffness, restitution, effectiveMass)
                        : voigtNoTensionImpact(stiffness, restitution, effectiveMass).duration;
}

//- Peak overlap [m] of an impact at speed v [m/s], exact for the damped
//  oscillator: u_max = (v/omega_d) exp(-zeta omega0 t_m) sin(omega_d t_m),
//  with omega_d t_m = atan(sqrt(1 - zeta^2) / zeta).  For e -> 1 this is
//  v sqrt(m*/K).
inline double voigtPeakOverlap(double stiffness, double restitution, double effectiveMass,
                               double impactSpeed)
{
    const VoigtOscillator o = voigtOscillator(stiffness, restitution, effectiveMass);
    const double phase = std::atan2(std::sqrt(1.0 - o.zeta * o.zeta), o.zeta);
    const double tm = phase / o.omegaD;
    return impactSpeed / o.omegaD * std::exp(-o.zeta * o.omega0 * tm) * std::sin(phase);
}

}  // namespace contact
}  // namespace bedflow

#endif
