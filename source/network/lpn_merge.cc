#include <deal.II/base/exceptions.h>

#include <kessel/network/lpn_merge.h>

#include <fstream>
#include <map>

namespace kessel::network
{
  void
  merge_outlet_network(nlohmann::ordered_json &model,
                       const unsigned int      vessel_id,
                       const std::string      &cap,
                       const std::string      &file,
                       const std::string      &inlet_name)
  {
    using json = nlohmann::ordered_json;
    const std::string where =
      "The 0D model: the LPN network of the outlet cap '" + cap + "' (" + file +
      ")";
    json lpn;
    {
      std::ifstream in(file);
      AssertThrow(in, dealii::ExcMessage(where + " cannot be read."));
      try
        {
          lpn = json::parse(in);
        }
      catch (const json::exception &e)
        {
          AssertThrow(false,
                      dealii::ExcMessage(where +
                                         " is not valid JSON: " + e.what()));
        }
    }
    for (const std::string key : {"chambers",
                                  "closed_loop_blocks",
                                  "initial_condition",
                                  "initial_condition_d"})
      AssertThrow(!lpn.contains(key),
                  dealii::ExcMessage(where + ": its \"" + key +
                                     "\" cannot be merged into the 0D "
                                     "model."));
    const std::string prefix = cap + ":";
    const auto renamed = [&](const std::string &name) { return prefix + name; };

    // The FLOW block that takes the outlet flow.
    std::string inlet = inlet_name;
    if (inlet.empty())
      for (const auto &bc : lpn.value("boundary_conditions", json::array()))
        if (bc.value("bc_type", "") == "FLOW")
          {
            AssertThrow(inlet.empty(),
                        dealii::ExcMessage(where +
                                           ": several FLOW boundary "
                                           "conditions; name the inlet."));
            inlet = bc.value("bc_name", "");
          }
    AssertThrow(!inlet.empty(),
                dealii::ExcMessage(where + ": no FLOW boundary condition to "
                                           "take the outlet flow."));

    bool inlet_seen = false;
    for (const auto &bc : lpn.value("boundary_conditions", json::array()))
      {
        if (bc.value("bc_name", "") == inlet)
          {
            AssertThrow(bc.value("bc_type", "") == "FLOW",
                        dealii::ExcMessage(where + ": '" + inlet +
                                           "' is not a FLOW boundary "
                                           "condition."));
            inlet_seen = true;
            continue;
          }
        json copy       = bc;
        copy["bc_name"] = renamed(bc.value("bc_name", ""));
        model["boundary_conditions"].push_back(copy);
      }
    AssertThrow(inlet_seen,
                dealii::ExcMessage(where + ": no FLOW boundary condition '" +
                                   inlet + "'."));

    // Vessels: new ids after the model's, names and boundary conditions
    // prefixed; the one the FLOW block fed.
    std::map<long, unsigned int> ids;
    unsigned int                 next = model["vessels"].size();
    long                         fed  = -1;
    for (const auto &v : lpn.value("vessels", json::array()))
      {
        json       copy   = v;
        const long old_id = v.value("vessel_id", -1L);
        AssertThrow(old_id >= 0 && ids.count(old_id) == 0,
                    dealii::ExcMessage(where + ": every vessel needs its own "
                                               "vessel_id."));
        ids[old_id]       = next;
        copy["vessel_id"] = next;
        copy["vessel_name"] =
          renamed(v.value("vessel_name", "V" + std::to_string(old_id)));
        if (copy.contains("boundary_conditions"))
          {
            json &b = copy["boundary_conditions"];
            for (const std::string side : {"inlet", "outlet"})
              if (b.contains(side))
                {
                  const std::string name = b[side].get<std::string>();
                  if (name != inlet)
                    b[side] = renamed(name);
                  else
                    {
                      AssertThrow(side == "inlet" && fed < 0,
                                  dealii::ExcMessage(
                                    where + ": the FLOW block '" + inlet +
                                    "' must feed the inlet of one vessel."));
                      fed = next;
                      b.erase(side);
                    }
                }
            if (b.empty())
              copy.erase("boundary_conditions");
          }
        model["vessels"].push_back(copy);
        ++next;
      }
    AssertThrow(fed >= 0,
                dealii::ExcMessage(where + ": the FLOW block '" + inlet +
                                   "' feeds no vessel."));

    for (const auto &j : lpn.value("junctions", json::array()))
      {
        json copy             = j;
        copy["junction_name"] = renamed(j.value("junction_name", "J"));
        for (const std::string side : {"inlet_vessels", "outlet_vessels"})
          {
            json list = json::array();
            for (const auto &id : j.value(side, json::array()))
              {
                AssertThrow(ids.count(id.get<long>()) != 0,
                            dealii::ExcMessage(where + ": a junction names "
                                                       "an unknown vessel."));
                list.push_back(ids.at(id.get<long>()));
              }
            copy[side] = list;
          }
        model["junctions"].push_back(copy);
      }
    for (const auto &v : lpn.value("valves", json::array()))
      {
        json copy    = v;
        copy["name"] = renamed(v.value("name", "valve"));
        for (const std::string end : {"upstream_block", "downstream_block"})
          if (copy.contains("params") && copy["params"].contains(end))
            {
              const std::string block = copy["params"][end];
              AssertThrow(block != inlet,
                          dealii::ExcMessage(where + ": a valve at the FLOW "
                                                     "block cannot be "
                                                     "merged."));
              copy["params"][end] = renamed(block);
            }
        model["valves"].push_back(copy);
      }

    // The model's vessel now ends in the network.
    for (auto &v : model["vessels"])
      if (v.value("vessel_id", -1L) == static_cast<long>(vessel_id))
        {
          v["boundary_conditions"].erase("outlet");
          if (v["boundary_conditions"].empty())
            v.erase("boundary_conditions");
        }
    json junction;
    junction["inlet_vessels"]  = json::array({vessel_id});
    junction["junction_name"]  = renamed("inlet");
    junction["junction_type"]  = "NORMAL_JUNCTION";
    junction["outlet_vessels"] = json::array({fed});
    model["junctions"].push_back(junction);
  }
} // namespace kessel::network
