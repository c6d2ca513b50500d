// The units promise of the parameter reference: every real-valued entry
// Kessel declares names its unit (or says it is dimensionless), and the
// check that enforces it finds entries that do not.
#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/parameter_reference.h>
#include <kessel/apps/run.h>

#include <iostream>

int
main()
{
  {
    dealii::ParameterHandler prm;
    kessel::apps::declare_parameters(prm);
    const auto missing = kessel::apps::entries_without_units(prm);
    std::cout << "Kessel's real-valued entries without a unit: "
              << missing.size() << '\n';
    for (const auto &m : missing)
      std::cout << "  " << m << '\n';
  }
  {
    // Entries the check must accept and reject.
    dealii::ParameterHandler prm;
    prm.enter_subsection("Probe");
    const std::vector<std::pair<std::string, std::string>> probes = {
      {"Bracketed", "Radius [cm]."},
      {"Parenthesised", "Time step (s)."},
      {"Dimensionless", "A ratio (dimensionless)."},
      {"Percent", "Tolerance, 0.01 = 1 %."},
      {"Word", "Resistance in dyn s/cm^5."},
      {"No unit", "The time step of the run."},
      {"Possessive", "The model's step size."},
      {"Empty", ""}};
    for (const auto &[name, text] : probes)
      prm.declare_entry(name, "1", dealii::Patterns::Double(), text);
    prm.declare_entry("Integer", "1", dealii::Patterns::Integer(), "A count.");
    prm.declare_entry("List",
                      "1, 2",
                      dealii::Patterns::List(dealii::Patterns::Double()),
                      "Lengths.");
    prm.leave_subsection();
    std::cout << "Probe entries without a unit:\n";
    for (const auto &m : kessel::apps::entries_without_units(prm))
      std::cout << "  " << m << '\n';
  }
}
