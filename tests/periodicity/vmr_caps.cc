// Real 3D outlet results of two Vascular Model Repository models
// (data/vmr-caps): each outlet's stored cycle against the limit
// cycle of its RCR driven by the stored flow. 0107_0001 (tau/T ~ 4.4) is
// not periodic: its cycle-mean pressures lie 1.4-1.5 % from the RCR limit
// cycle; 0140_2001 (tau/T ~ 1.6) is within 0.1 %.

#include <kessel/base/table.h>
#include <kessel/periodicity/outlet_models.h>
#include <kessel/periodicity/report.h>

#include <iostream>

int
main()
{
  using namespace kessel;
  for (const std::string model : {"0107_0001", "0140_2001"})
    {
      const std::string dir = std::string(KESSEL_DATA) + "/vmr-caps/";
      const auto        bcs =
        periodicity::read_outlet_models(dir + model + "_rcr.json");
      const auto table = base::Table::read(dir + model + "_caps.csv");
      std::vector<periodicity::OutletHistory> outlets;
      for (const auto &[name, model] : bcs.outlets)
        outlets.push_back(
          {name, model, table.column("Q_" + name), table.column("p_" + name)});
      const auto &time = table.column("time");
      const auto  analysis =
        periodicity::analyse(time, outlets, bcs.period, 0.01, time.front());
      std::cout << "== " << model << '\n';
      periodicity::print_periodicity_report(analysis, std::cout);
    }
}
