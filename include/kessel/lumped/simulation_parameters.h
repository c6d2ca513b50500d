#ifndef KESSEL_LUMPED_SIMULATION_PARAMETERS_H
#define KESSEL_LUMPED_SIMULATION_PARAMETERS_H

namespace kessel::lumped
{
  /**
   * The `simulation_parameters` of an svZeroDSolver input, with its
   * defaults. Times in s.
   */
  struct SimulationParameters
  {
    unsigned int number_of_cardiac_cycles             = 1;
    unsigned int number_of_time_pts_per_cardiac_cycle = 0;
    double       absolute_tolerance                   = 1e-8;
    unsigned int maximum_nonlinear_iterations         = 30;
    bool         steady_initial                       = true;
    double       rho_infinity                         = 0.5;
    bool         output_variable_based                = false;
    unsigned int output_interval                      = 1;
    bool         output_mean_only                     = false;
    bool         output_derivative                    = false;
    bool         output_all_cycles                    = false;
    bool         use_cycle_to_cycle_error             = false;
    double       cycle_to_cycle_percent_error         = 1.0;
    /// Cardiac period in s; negative means "from the time tables".
    double cardiac_period = -1.;
  };
} // namespace kessel::lumped

#endif
