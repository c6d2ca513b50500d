// Periodic tables: linear interpolation, wrapping into the period (also for
// negative times and tables not starting at 0), derivative, and the time
// average against the exact integral of the piecewise-linear interpolant;
// a table whose last value is not its first (SimVascular's demo inflow):
// at every whole number of periods, summed over steps with their rounding
// errors or not, its first value.

#include <kessel/base/time_series.h>

#include <cmath>
#include <iomanip>
#include <iostream>

int
main()
{
  using kessel::base::TimeSeries;
  // A triangle on [0.2, 1.2] s (period 1 s): 0 -> 4 -> 0 cm^3/s.
  const TimeSeries q({0.2, 0.7, 1.2}, {0., 4., 0.}, "triangle");
  auto             exact = [](double t) {
    double s = std::fmod(t - 0.2, 1.0);
    if (s < 0)
      s += 1.0;
    return s < 0.5 ? 8. * s : 8. * (1. - s);
  };
  double max_error = 0.;
  for (double t = -3.; t <= 5.; t += 0.0137)
    max_error = std::max(max_error, std::abs(q.value(t) - exact(t)));
  std::cout << "period " << q.period() << " s\n";
  std::cout << "max interpolation error below 1e-12: "
            << (max_error < 1e-12 ? "yes" : "no") << '\n';
  std::cout << "value at 0.45 s: " << q.value(0.45)
            << ", at 2.45 s: " << q.value(2.45)
            << ", at -0.55 s: " << q.value(-0.55) << '\n';
  std::cout << "derivative at 0.3 s: " << q.derivative(0.3)
            << ", at 1.0 s: " << q.derivative(1.0) << '\n';
  // Exact time average of the triangle: 2; arithmetic sample mean: 4/3.
  std::cout << "time average " << q.time_average() << " (exact 2), sample mean "
            << q.sample_mean() << " (exact 1.33333)\n";
  {
    // 1.8682 at 0 s, 1.0367 at the period's end, 0.588 s (the demo's).
    const TimeSeries jump({0., 0.3, 0.588}, {1.8682, 20., 1.0367}, "jump");
    double           t = 0., largest = 0.;
    for (unsigned int n = 1; n <= 1000; ++n)
      {
        t += 0.00588;
        if (n % 100 == 0)
          largest = std::max(largest, std::abs(jump.value(t) - 1.8682));
      }
    std::cout << "non-periodic table at 10 cycle ends summed over 100 steps "
                 "each (t = "
              << std::setprecision(17) << t << std::setprecision(6)
              << " s): its first value: " << (largest < 1e-9 ? "yes" : "NO")
              << "; just before the end: " << jump.value(0.588 - 1e-6)
              << '\n';
  }
  const TimeSeries c(7.5);
  std::cout << "constant: " << c.value(123.4) << ", period " << c.period()
            << ", average " << c.time_average() << '\n';
}
