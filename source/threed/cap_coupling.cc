// The caps closed by tractions: outlets with their own 0D models (each
// P_k(Q_k), a diagonal dP/dQ) and one 0D network coupled at several caps
// (P(Q_1..Q_k), a full k x k dP/dQ: a closed loop whose heart feeds the
// inlet and whose beds take the outlets' flows). Both enter the Newton
// matrix as one rank-k term V S V^T (SystemOperator, BlockPreconditioner).
#include <deal.II/base/mpi.h>

#include <kessel/coupling/lumped_network.h>
#include <kessel/threed/navier_stokes.h>

#include "navier_stokes_data.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace kessel::threed
{
  void
  NavierStokes::set_inlet(const unsigned int             face_id,
                          std::shared_ptr<InflowProfile> profile)
  {
    AssertThrow(d->caps.empty() || face_id == d->inlet_id,
                dealii::ExcMessage("The inlet cap cannot move after setup."));
    d->inlet_id = face_id;
    d->inlet    = profile;
    for (const auto &cap : d->caps)
      if (cap.id == face_id)
        d->inlet->set_outward_normal(cap.normal);
  }



  void
  NavierStokes::set_outlet(const unsigned int                     face_id,
                           std::shared_ptr<coupling::OutletModel> model)
  {
    d->outlets[face_id] = model;
    for (auto &cap : d->caps)
      if (cap.id == face_id)
        {
          AssertThrow(cap.outlet != nullptr,
                      dealii::ExcMessage("The inlet cannot become an outlet."));
          cap.outlet = model;
        }
  }



  void
  NavierStokes::set_network(
    std::shared_ptr<coupling::LumpedNetworkCoupling> network,
    const std::vector<unsigned int>                 &face_ids)
  {
    AssertThrow(d->caps.empty(),
                dealii::ExcMessage("The 0D network is set before setup()."));
    AssertThrow(network != nullptr && network->n_faces() == face_ids.size(),
                dealii::ExcMessage(
                  "The 0D network couples " +
                  std::to_string(network ? network->n_faces() : 0) +
                  " faces, but " + std::to_string(face_ids.size()) +
                  " caps are mapped to it."));
    AssertThrow(
      std::set<unsigned int>(face_ids.begin(), face_ids.end()).size() ==
        face_ids.size(),
      dealii::ExcMessage("A cap is mapped twice to the 0D network's faces."));
    d->network       = std::move(network);
    d->network_faces = face_ids;
  }



  void
  NavierStokes::begin_cap_step(const double dt)
  {
    std::vector<double> network_flows(d->network_faces.size(), 0.);
    for (auto &cap : d->caps)
      if (cap.coupled())
        {
          cap.flow_start = cap.weights.block(0) * d->old_solution.block(0);
          if (cap.outlet)
            cap.outlet->begin_step(d->time, dt, cap.flow_start);
          else
            network_flows[cap.network_face] = cap.flow_start;
        }
    if (d->network)
      d->network->begin_step(d->time, dt, network_flows);
  }



  dealii::FullMatrix<double>
  NavierStokes::add_cap_tractions()
  {
    // The flows of the current iterate, and where each coupled cap sits in
    // the rank-k term.
    std::vector<double>       flows(d->caps.size(), 0.);
    std::vector<unsigned int> slot(d->caps.size(), 0);
    std::vector<double>       network_flows(d->network_faces.size(), 0.);
    std::vector<unsigned int> network_slot(d->network_faces.size(), 0);
    unsigned int              k = 0;
    for (unsigned int c = 0; c < d->caps.size(); ++c)
      if (const auto &cap = d->caps[c]; cap.coupled())
        {
          flows[c] = cap.weights.block(0) * d->solution.block(0);
          slot[c]  = k++;
          if (cap.network_face >= 0)
            {
              network_flows[cap.network_face] = flows[c];
              network_slot[cap.network_face]  = slot[c];
            }
        }
    dealii::FullMatrix<double> scales(k, k);
    for (unsigned int c = 0; c < d->caps.size(); ++c)
      if (const auto &cap = d->caps[c]; cap.outlet)
        {
          d->rhs.block(0).add(-cap.outlet->pressure(flows[c]), cap.coupling);
          scales(slot[c], slot[c]) = cap.outlet->dpressure_dflow(flows[c]);
        }
    if (d->network)
      {
        // Every rank steps its own copy of the network: the flows are
        // global sums, so all copies agree.
        const std::vector<double> pressures =
          d->network->pressures(network_flows);
        const dealii::FullMatrix<double> dp =
          d->network->jacobian(network_flows);
        for (const auto &cap : d->caps)
          if (cap.network_face >= 0)
            d->rhs.block(0).add(-pressures[cap.network_face], cap.coupling);
        for (unsigned int i = 0; i < network_slot.size(); ++i)
          for (unsigned int j = 0; j < network_slot.size(); ++j)
            scales(network_slot[i], network_slot[j]) = dp(i, j);
      }
    return scales;
  }



  std::pair<double, double>
  NavierStokes::commit_caps()
  {
    double              balance = 0., inflow = 0.;
    std::vector<double> network_flows(d->network_faces.size(), 0.);
    for (auto &cap : d->caps)
      {
        const double q = cap.weights.block(0) * d->solution.block(0);
        balance += q;
        if (cap.outlet)
          cap.outlet->commit(q);
        else if (cap.network_face >= 0)
          {
            network_flows[cap.network_face] = q;
            inflow += std::max(0., -q);
          }
        else
          inflow += std::abs(q);
      }
    if (d->network)
      d->network->commit(network_flows);
    return {balance, inflow};
  }
} // namespace kessel::threed
