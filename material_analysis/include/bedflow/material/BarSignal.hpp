// BarSignal: signal operations on uniformly sampled bar-gauge records.
#pragma once

#include <complex>
#include <functional>
#include <memory>
#include <vector>

namespace bedflow::material {

//- Zero-phase low-pass: 2nd-order Butterworth run forward then backward
//- (no time shift), ends padded by odd reflection. cutoff and sampling in Hz.
std::vector<double> zeroPhaseLowPass(const std::vector<double>& x, double cutoff, double sampling);

//- y(t) = x(t - delay) by linear interpolation (delay in samples, any sign);
//- outside the record the end values are held.
std::vector<double> delayed(const std::vector<double>& x, double delaySamples);

//- Rayleigh-Love (lateral inertia) approximation of first-mode dispersion:
//- wavenumber k(omega) = omega / sqrt(c0^2 - (nu r_g omega)^2), r_g = radius/sqrt 2.
//- Frequencies above the cutoff c0/(nu r_g) do not propagate (set to zero).
struct LoveDispersion {
    double waveSpeed;    //- c0 [m/s]
    double poissonRatio; //- nu [-]
    double radius;       //- bar radius [m]
};

//- Propagate a wave recorded at one place by `distance` [m] (> 0: forward,
//- with dispersion; < 0: backward, undoing it), sampled every dt [s].
std::vector<double> propagate(const std::vector<double>& x, double dt, double distance,
                              const LoveDispersion& bar);

//- The same with any dispersion relation: wavenumber(omega) [1/m], odd in
//- omega; a NaN wavenumber means "does not propagate" (set to zero).
std::vector<double> propagate(const std::vector<double>& x, double dt, double distance,
                              const std::function<double(double)>& wavenumber);

//- A propagation over a fixed distance for records of a fixed length, set up
//- once (transfer function, FFT plan) and applied to many signals.
class BarPropagator {
public:
    BarPropagator(std::size_t length, double dt, double distance,
                  const std::function<double(double)>& wavenumber);
    ~BarPropagator();
    std::vector<double> operator()(const std::vector<double>& x) const;

private:
    struct Plan;
    std::size_t length_;
    std::vector<std::complex<double>> transfer_; //- half spectrum
    std::unique_ptr<Plan> plan_;
};

//- First sample where |x - baseline| exceeds `fraction` of its peak, moved
//- back to where the rise starts (linear extrapolation of the 10-50 % rise).
std::size_t pulseStart(const std::vector<double>& x, double fraction = 0.1);

//- Mean of x[0, n).
double meanOf(const std::vector<double>& x, std::size_t n);

//- The quiet stretch before a record's first pulse, found from the record:
//- a provisional level (median of the first 16 samples) is removed, the
//- pulse start detected on what is left, and the window ends `margin`
//- samples before it. offset and noise are the window's mean and standard
//- deviation; peak the largest |x - offset|.
struct Pretrigger {
    std::size_t end = 0;     //- window [0, end)
    std::size_t start = 0;   //- pulse start (sample)
    double offset = 0.0;
    double noise = 0.0;
    double peak = 0.0;
    double headNoise = 0.0;  //- rms about the provisional level, first 16 samples
    double headPeak = 0.0;   //- largest |x - provisional level|
};
Pretrigger findPretrigger(const std::vector<double>& x, std::size_t margin = 5);

//- Delay d [samples] with y(k) ~ x(k - d) near the rise of x that starts at
//- sample `riseStart`, by cross-correlating the central differences of x
//- and y over the rise (a plateau carries no timing information), searched
//- within expected +- maxDeviation and refined by a parabola through the
//- best three lags. NaN if the best lag is on the search edge or the
//- correlation is not positive.
double estimateDelay(const std::vector<double>& x, const std::vector<double>& y, std::size_t riseStart,
                     double expected, double maxDeviation, std::size_t maxWindowEnd);

} // namespace bedflow::material
