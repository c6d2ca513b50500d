#include <kessel/lumped/block.h>

namespace kessel::lumped
{
  LocalAssembler::LocalAssembler(dealii::Vector<double>       &residual,
                                 dealii::SparseMatrix<double> *jacobian,
                                 const double                  coefficient_y,
                                 const double                  coefficient_ydot,
                                 const std::vector<unsigned int> &equations,
                                 const std::vector<unsigned int> &variables,
                                 const dealii::Vector<double>    &y,
                                 const dealii::Vector<double>    &ydot)
    : global_residual(residual)
    , jacobian(jacobian)
    , coefficient_y(coefficient_y)
    , coefficient_ydot(coefficient_ydot)
    , equations(equations)
    , variables(variables)
    , global_y(y)
    , global_ydot(ydot)
  {}



  Block::Block(const std::string &name, const std::string &type)
    : block_name(name)
    , block_type(type)
  {}



  const std::string &
  Block::name() const
  {
    return block_name;
  }



  const std::string &
  Block::type() const
  {
    return block_type;
  }



  unsigned int
  Block::n_internal_variables() const
  {
    return 0;
  }



  std::vector<std::string>
  Block::internal_variable_names() const
  {
    return {};
  }


  std::vector<const base::TimeSeries *>
  Block::time_tables() const
  {
    return {};
  }



  void
  Block::initialize(const double,
                    const std::vector<double> &,
                    const std::vector<double> &)
  {}



  void
  Block::set_steady(const bool steady_mode)
  {
    steady = steady_mode;
  }



  void
  Block::set_cardiac_period(const double)
  {}



  std::vector<std::pair<std::string, unsigned int>>
  Block::foreign_variables() const
  {
    return {};
  }



  bool
  Block::switches() const
  {
    return false;
  }



  void
  Block::post_solve(dealii::Vector<double> &) const
  {}
} // namespace kessel::lumped
