// The outlets of the star-network tests (outlet_shooting, star_network): an
// RCR (tau 0.6 s) and two coronaries (svZeroDSolver's CORONARY, slowest
// tau/T about 3.4) with a pulsatile intramyocardial pressure Pim(t), CGS.
#ifndef KESSEL_TESTS_CORONARY_STAR_H
#define KESSEL_TESTS_CORONARY_STAR_H

#include <kessel/lumped/coronary.h>
#include <kessel/lumped/windkessel.h>

#include <cmath>
#include <vector>

namespace coronary_star
{
  inline void
  set_outlets(kessel::lumped::RCRParameters &rcr,
              kessel::lumped::CoronaryBC::Parameters (&cor)[2])
  {
    rcr.proximal_resistance = 150.;
    rcr.distal_resistance   = 1500.;
    rcr.capacitance         = 4.e-4;
    rcr.distal_pressure     = 5000.;
    const double ra1[] = {100., 80.}, rv[] = {2000., 2500.},
                 cc[] = {1.5e-3, 1.0e-3};
    for (unsigned int k = 0; k < 2; ++k)
      {
        cor[k].Ra  = ra1[k];
        cor[k].Ram = 200.;
        cor[k].Rv  = rv[k];
        cor[k].Ca  = 2.e-4;
        cor[k].Cim = cc[k];
        cor[k].Pv  = 1000.;
        std::vector<double> t, v;
        for (unsigned int i = 0; i <= 20; ++i)
          {
            t.push_back(i / 20.);
            v.push_back(i < 8 ? 4.e4 * std::sin(M_PI * i / 8.) : 0.);
          }
        cor[k].Pim = kessel::base::TimeSeries(t, v, "Pim");
      }
  }
} // namespace coronary_star

#endif
