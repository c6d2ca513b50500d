#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/rtree.h>

#include <kessel/threed/point_values.h>

#include <map>

namespace kessel::threed
{
  namespace bgi = boost::geometry::index;

  struct PointValues::Index
  {
    using Entry = std::pair<dealii::BoundingBox<3>,
                            dealii::DoFHandler<3>::active_cell_iterator>;
    bgi::rtree<Entry, bgi::linear<16>> tree;
  };



  PointValues::PointValues(const dealii::Mapping<3>    &mapping,
                           const dealii::DoFHandler<3> &dof)
    : mapping(mapping)
    , dof(dof)
    , index(std::make_unique<Index>())
  {
    std::vector<Index::Entry> entries;
    for (const auto &cell : dof.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          auto box = cell->bounding_box();
          box.extend(1e-10 * cell->diameter());
          entries.emplace_back(box, cell);
        }
    index->tree = decltype(index->tree)(entries.begin(), entries.end());
  }



  PointValues::~PointValues() = default;



  std::vector<dealii::Tensor<1, 4>>
  PointValues::evaluate(const std::vector<dealii::Point<3>> &points,
                        const dealii::TrilinosWrappers::MPI::BlockVector &field,
                        std::vector<bool> *inside) const
  {
    const MPI_Comm     comm  = dof.get_communicator();
    const unsigned int rank  = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);

    // Everyone's points, in rank order.
    std::vector<double> mine;
    for (const auto &p : points)
      for (unsigned int c = 0; c < 3; ++c)
        mine.push_back(p[c]);
    const auto gathered = dealii::Utilities::MPI::all_gather(comm, mine);
    std::vector<dealii::Point<3>> all;
    std::vector<std::size_t>      first(ranks + 1, 0);
    for (unsigned int r = 0; r < ranks; ++r)
      {
        for (std::size_t i = 0; i < gathered[r].size(); i += 3)
          all.emplace_back(gathered[r][i],
                           gathered[r][i + 1],
                           gathered[r][i + 2]);
        first[r + 1] = all.size();
      }

    // Points in my cells, grouped by cell.
    std::map<dealii::DoFHandler<3>::active_cell_iterator,
             std::vector<std::pair<std::size_t, dealii::Point<3>>>>
                              by_cell;
    std::vector<unsigned int> owner(all.size(), ranks);
    std::vector<Index::Entry> hits;
    for (std::size_t k = 0; k < all.size(); ++k)
      {
        hits.clear();
        index->tree.query(bgi::intersects(all[k]), std::back_inserter(hits));
        for (const auto &[box, cell] : hits)
          try
            {
              const auto unit =
                mapping.transform_real_to_unit_cell(cell, all[k]);
              if (cell->reference_cell().contains_point(unit, 1e-10))
                {
                  by_cell[cell].emplace_back(k, unit);
                  owner[k] = rank;
                  break;
                }
            }
          catch (const dealii::Mapping<3>::ExcTransformationFailed &)
            {}
      }
    std::vector<unsigned int> lowest(owner.size());
    MPI_Allreduce(
      owner.data(), lowest.data(), owner.size(), MPI_UNSIGNED, MPI_MIN, comm);

    std::vector<double>                          values(4 * all.size(), 0.);
    const auto                                  &fe = dof.get_fe();
    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &[cell, list] : by_cell)
      {
        std::vector<dealii::Point<3>> unit;
        for (const auto &[k, u] : list)
          unit.push_back(u);
        dealii::FEValues<3> fe_values(mapping,
                                      fe,
                                      dealii::Quadrature<3>(unit),
                                      dealii::update_values);
        fe_values.reinit(cell);
        std::vector<dealii::Vector<double>> v(unit.size(),
                                              dealii::Vector<double>(4));
        fe_values.get_function_values(field, v);
        for (std::size_t q = 0; q < list.size(); ++q)
          if (lowest[list[q].first] == rank)
            for (unsigned int c = 0; c < 4; ++c)
              values[4 * list[q].first + c] = v[q][c];
      }
    dealii::Utilities::MPI::sum(values, comm, values);

    if (inside)
      {
        inside->resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
          (*inside)[i] = lowest[first[rank] + i] < ranks;
      }
    std::vector<dealii::Tensor<1, 4>> result(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      for (unsigned int c = 0; c < 4; ++c)
        result[i][c] = values[4 * (first[rank] + i) + c];
    return result;
  }
} // namespace kessel::threed
