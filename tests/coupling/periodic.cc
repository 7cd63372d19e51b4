// Kernel supports across periodic boundaries (Transfer::set_periodic_box):
// on the unit square / cube with periodic pairs (x, or x and y), uniform or
// refined next to x = 0 only (then the periodicity constraints of the fine
// side interpolate from the coarse one), for points near, on and beyond
// the periodic boundaries (also several periods away):
// - reproduction: sum phi = 1 and sum phi x_J = x for the unwrapped point
//   (rkpm c = 1.2, 2; fe), to 1e-12; peskin4 too where every direction is
//   periodic on a uniform mesh (no wall, no change of h);
// - interpolation of a field that is periodic (constant along the periodic
//   directions, linear in the others) is exact, values and gradients; a
//   point and its translate by whole periods get the same values;
// - spreading keeps the total force and mass to 1e-12 (the periodicity-
//   constrained DoFs pass theirs to their masters and hold nothing) and is
//   the transpose of interpolation on constrained vectors, for every
//   kernel;
// - on the uniform mesh the merged (node position, weight) list of a point
//   next to the boundary is that of its translate by half a period: the
//   support continues through the boundary as through the interior;
// - make_periodic_box() refuses a pair that is not two opposite faces.
// 1 and 2 ranks.
#include <ifem/base/periodic_box.h>

#include <deal.II/grid/grid_tools.h>

#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace coupling_tests;

namespace
{
  template <int dim>
  struct PeriodicFluid
  {
    PeriodicFluid(const std::vector<unsigned int> &directions,
                  const bool                       refined)
        : tria(MPI_COMM_WORLD)
        , fe(FESystem<dim>(FE_Q<dim>(1), dim), 1, FE_Q<dim>(1), 1)
        , dof_handler(tria)
    {
      GridGenerator::hyper_cube(tria, 0., 1., true);
      std::vector<
        GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>>
                                               pairs;
      std::vector<std::array<unsigned int, 3>> box_pairs;
      for (const unsigned int d : directions)
        {
          GridTools::collect_periodic_faces(tria, 2 * d, 2 * d + 1, d, pairs);
          box_pairs.push_back({2 * d, 2 * d + 1, d});
        }
      tria.add_periodicity(pairs);
      tria.refine_global(dim == 2 ? 4 : 3);
      if (refined)
        {
          for (const auto &cell : tria.active_cell_iterators())
            if (cell->is_locally_owned() && cell->center()[0] < 0.2)
              cell->set_refine_flag();
          tria.execute_coarsening_and_refinement();
        }
      box = ifem::make_periodic_box(tria, box_pairs);
      dof_handler.distribute_dofs(fe);
      owned    = dof_handler.locally_owned_dofs();
      relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
      constraints.reinit(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      std::vector<
        GridTools::PeriodicFacePair<typename DoFHandler<dim>::cell_iterator>>
        dof_pairs;
      for (const unsigned int d : directions)
        GridTools::collect_periodic_faces(dof_handler,
                                          2 * d,
                                          2 * d + 1,
                                          d,
                                          dof_pairs);
      DoFTools::make_periodicity_constraints<dim, dim>(dof_pairs, constraints);
      constraints.close();
    }

    /** The ghosted vector of @p f at the nodes, constraints distributed. */
    TrilinosWrappers::MPI::Vector
    field(const std::function<Tensor<1, dim>(const Point<dim> &)> &f) const
    {
      TrilinosWrappers::MPI::Vector        v(owned, MPI_COMM_WORLD);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                const unsigned int c = fe.system_to_component_index(i).first;
                if (c < dim && owned.is_element(dofs[i]))
                  v[dofs[i]] = f(cell->vertex(i / (dim + 1)))[c];
              }
          }
      v.compress(VectorOperation::insert);
      constraints.distribute(v);
      TrilinosWrappers::MPI::Vector ghosted(owned, relevant, MPI_COMM_WORLD);
      ghosted = v;
      return ghosted;
    }

    parallel::distributed::Triangulation<dim> tria;
    FESystem<dim>                             fe;
    DoFHandler<dim>                           dof_handler;
    IndexSet                                  owned, relevant;
    AffineConstraints<double>                 constraints;
    ifem::PeriodicBox<dim>                    box;
  };

  /** Points near and across the periodic boundaries, some periods away. */
  template <int dim>
  std::vector<Point<dim>>
  periodic_points(const ifem::PeriodicBox<dim> &box)
  {
    std::mt19937                           gen(7);
    std::uniform_real_distribution<double> u(0., 1.), band(-0.08, 0.08);
    std::vector<Point<dim>>                p;
    for (unsigned int i = 0; i < 60; ++i)
      {
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = box.periodic[d] ? band(gen) : 0.05 + 0.9 * u(gen);
        // on the boundary itself, and some periods away
        if (i % 10 == 0)
          x[0] = 0.;
        if (i % 10 == 1)
          x[0] = 1.;
        if (i % 7 == 2)
          x[0] += 3.;
        if (i % 7 == 3)
          x[0] -= 2.;
        p.push_back(x);
      }
    return p;
  }

  /** sum phi - 1 and sum phi (x_J - x), over all ranks, per point. */
  template <int dim>
  std::pair<double, double>
  global_reproduction_error(const ifem::coupling::Transfer<dim> &transfer)
  {
    const unsigned int  n = transfer.n_points();
    std::vector<double> sums(n * (dim + 1), 0.);
    for (unsigned int i = 0; i < n; ++i)
      for (const auto &w : transfer.local_weights(i))
        {
          sums[i * (dim + 1)] += w.second;
          for (unsigned int d = 0; d < dim; ++d)
            sums[i * (dim + 1) + 1 + d]
              += w.second * (w.first[d] - transfer.get_points()[i][d]);
        }
    MPI_Allreduce(MPI_IN_PLACE,
                  sums.data(),
                  sums.size(),
                  MPI_DOUBLE,
                  MPI_SUM,
                  MPI_COMM_WORLD);
    double e0 = 0, e1 = 0;
    for (unsigned int i = 0; i < n; ++i)
      {
        e0 = std::max(e0, std::abs(sums[i * (dim + 1)] - 1.));
        for (unsigned int d = 0; d < dim; ++d)
          e1 = std::max(e1, std::abs(sums[i * (dim + 1) + 1 + d]));
      }
    return {e0, e1};
  }

  /**
   * The weights of point @p i of all ranks as (x_J - x, phi) pairs, with
   * the pairs at one relative position summed (the two nodes of a
   * periodic pair, each with its side's volume, are one node of the
   * continued mesh), sorted by position, zero weights left out.
   */
  template <int dim>
  std::vector<std::pair<Tensor<1, dim>, double>>
  merged_weights(const ifem::coupling::Transfer<dim> &transfer,
                 const unsigned int                   i)
  {
    std::vector<double> flat;
    for (const auto &w : transfer.local_weights(i))
      {
        for (unsigned int d = 0; d < dim; ++d)
          flat.push_back(w.first[d] - transfer.get_points()[i][d]);
        flat.push_back(w.second);
      }
    std::vector<std::pair<Tensor<1, dim>, double>> all;
    for (const auto &part : Utilities::MPI::all_gather(MPI_COMM_WORLD, flat))
      for (unsigned int k = 0; k < part.size(); k += dim + 1)
        {
          Tensor<1, dim> y;
          for (unsigned int d = 0; d < dim; ++d)
            y[d] = part[k + d];
          all.emplace_back(y, part[k + dim]);
        }
    const auto key = [](const Tensor<1, dim> &y) {
      std::array<long, dim> k;
      for (unsigned int d = 0; d < dim; ++d)
        k[d] = std::lround(y[d] * 1e8);
      return k;
    };
    std::sort(all.begin(), all.end(), [&](const auto &a, const auto &b) {
      return key(a.first) < key(b.first);
    });
    std::vector<std::pair<Tensor<1, dim>, double>> merged;
    for (const auto &w : all)
      if (!merged.empty() && key(merged.back().first) == key(w.first))
        merged.back().second += w.second;
      else
        merged.push_back(w);
    // fe on a face: the nodes of the other side have weight zero, and
    // which cell holds the point depends on the cell ids
    merged.erase(std::remove_if(merged.begin(),
                                merged.end(),
                                [](const auto &w) {
                                  return std::abs(w.second) < 1e-14;
                                }),
                 merged.end());
    return merged;
  }

  /** max |phi - phi'| and whether the positions agree, over the points. */
  template <int dim>
  std::pair<double, bool>
  compare_weights(const ifem::coupling::Transfer<dim> &a,
                  const ifem::coupling::Transfer<dim> &b)
  {
    double error = 0;
    bool   same  = true;
    for (unsigned int i = 0; i < a.n_points(); ++i)
      {
        const auto wa = merged_weights(a, i), wb = merged_weights(b, i);
        same = same && wa.size() == wb.size();
        for (unsigned int k = 0; same && k < wa.size(); ++k)
          {
            same  = same && (wa[k].first - wb[k].first).norm() < 1e-10;
            error = std::max(error, std::abs(wa[k].second - wb[k].second));
          }
      }
    return {error, same};
  }

  template <int dim>
  void
  run(const std::vector<unsigned int> &directions, const bool refined)
  {
    PeriodicFluid<dim> fluid(directions, refined);
    const bool         all_periodic = directions.size() == dim;
    std::string        name         = std::to_string(dim) + "d periodic in";
    for (const unsigned int d : directions)
      name += " " + std::to_string(d);
    name += refined ? ", refined at x = 0" : ", uniform";

    const auto points = periodic_points(fluid.box);
    // a field constant along the periodic directions, linear in the others
    Tensor<1, dim> a;
    Tensor<2, dim> B;
    for (unsigned int c = 0; c < dim; ++c)
      {
        a[c] = 1. + 0.5 * c;
        for (unsigned int d = 0; d < dim; ++d)
          if (!fluid.box.periodic[d])
            B[c][d] = 0.3 + 0.2 * c - 0.1 * d;
      }
    const auto linear = [&](const Point<dim> &x) {
      return Tensor<1, dim>(a + B * Tensor<1, dim>(x));
    };
    const auto v_linear = fluid.field(linear);
    // a random field that satisfies the constraints (its values depend on
    // the partition, which the checks do not)
    std::mt19937                           gen(11);
    std::uniform_real_distribution<double> u(-1., 1.);
    const auto v_random = fluid.field([&](const Point<dim> &) {
      Tensor<1, dim> t;
      for (unsigned int d = 0; d < dim; ++d)
        t[d] = u(gen);
      return t;
    });
    // the loads: the same on every rank
    std::mt19937                load_gen(13);
    std::vector<Tensor<1, dim>> forces(points.size());
    std::vector<double>         masses(points.size());
    Tensor<1, dim>              total;
    double                      total_mass = 0, scale = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        for (unsigned int d = 0; d < dim; ++d)
          forces[i][d] = u(load_gen);
        masses[i] = 1.5 + u(load_gen);
        total += forces[i];
        total_mass += masses[i];
        scale += forces[i].norm();
      }
    // the same points translated by whole periods
    std::vector<Point<dim>> moved = points;
    for (auto &x : moved)
      for (unsigned int d = 0; d < dim; ++d)
        if (fluid.box.periodic[d])
          x[d] += (d == 0 ? -4. : 2.) * fluid.box.period(d);

    std::vector<ifem::coupling::TransferParameters> kernels
      = {{"rkpm", 1.2}, {"rkpm", 2.}, {"fe", 1.2}};
    if (all_periodic && !refined)
      kernels.push_back({"peskin4", 1.2});
    for (const auto &k : kernels)
      {
        const std::string what
          = name + ", " + k.kernel
            + (k.kernel == "rkpm" ? " c = " + std::to_string(k.dilation_factor)
                                  : "");
        ifem::coupling::Transfer<dim> transfer(k);
        transfer.set_periodic_box(fluid.box);
        transfer.reinit(fluid.dof_handler, fluid.constraints, points);

        const auto [e0, e1] = global_reproduction_error(transfer);
        ifem_tests::check_close(what + ": sum phi - 1", e0, 0, 1e-12);
        ifem_tests::check_close(what + ": sum phi (x_J - x)", e1, 0, 1e-12);

        std::vector<Tensor<1, dim>> v;
        std::vector<Tensor<2, dim>> grad;
        transfer.interpolate(v_linear, v);
        transfer.interpolate_gradient(v_linear, grad);
        double ev = 0, eg = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          {
            ev = std::max(ev, (v[i] - linear(points[i])).norm());
            eg = std::max(eg, (grad[i] - B).norm());
          }
        ifem_tests::check_close(what + ": periodic linear field", ev, 0, 1e-12);
        ifem_tests::check_close(what + ": its gradient", eg, 0, 1e-11);

        // a point and its translate by whole periods
        std::vector<Tensor<1, dim>> v_a, v_b;
        transfer.interpolate(v_random, v_a);
        ifem::coupling::Transfer<dim> shifted(k);
        shifted.set_periodic_box(fluid.box);
        shifted.reinit(fluid.dof_handler, fluid.constraints, moved);
        shifted.interpolate(v_random, v_b);
        double e_shift = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          e_shift = std::max(e_shift, (v_a[i] - v_b[i]).norm());
        ifem_tests::check_close(what + ": translate by periods",
                                e_shift,
                                0,
                                1e-12);

        // on the uniform mesh, the weights of a point next to a periodic
        // boundary are those of its translate by half a period, which
        // the mesh maps onto itself: the support continues through the
        // boundary as through the interior
        if (!refined)
          {
            std::vector<Point<dim>> inner = points;
            for (auto &x : inner)
              for (unsigned int d = 0; d < dim; ++d)
                if (fluid.box.periodic[d])
                  x[d] += 0.5 * fluid.box.period(d);
            ifem::coupling::Transfer<dim> interior(k);
            interior.set_periodic_box(fluid.box);
            interior.reinit(fluid.dof_handler, fluid.constraints, inner);
            const auto [error, same] = compare_weights(transfer, interior);
            ifem_tests::check(what + ": the same nodes as half a period away",
                              same);
            ifem_tests::check_close(what
                                      + ": the same weights as half a period "
                                        "away",
                                    error,
                                    0,
                                    1e-12);
          }

        // total force and mass, nothing on a constrained DoF, adjointness
        TrilinosWrappers::MPI::Vector F(fluid.owned, MPI_COMM_WORLD),
          M(fluid.owned, MPI_COMM_WORLD);
        transfer.spread(forces, F);
        transfer.spread_scalar(masses, M);
        Tensor<1, dim> spread_total;
        double         spread_mass = 0, on_constrained = 0;
        std::vector<types::global_dof_index> dofs(fluid.fe.n_dofs_per_cell());
        std::vector<bool> seen(fluid.dof_handler.n_dofs(), false);
        for (const auto &cell : fluid.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(dofs);
              for (unsigned int i = 0; i < dofs.size(); ++i)
                {
                  const unsigned int c
                    = fluid.fe.system_to_component_index(i).first;
                  if (c >= dim || !fluid.owned.is_element(dofs[i])
                      || seen[dofs[i]])
                    continue;
                  seen[dofs[i]] = true;
                  spread_total[c] += F[dofs[i]];
                  if (c == 0)
                    spread_mass += M[dofs[i]];
                  if (fluid.constraints.is_constrained(dofs[i]))
                    on_constrained
                      = std::max(on_constrained,
                                 std::abs(F[dofs[i]]) + std::abs(M[dofs[i]]));
                }
            }
        for (unsigned int d = 0; d < dim; ++d)
          spread_total[d]
            = Utilities::MPI::sum(spread_total[d], MPI_COMM_WORLD);
        spread_mass    = Utilities::MPI::sum(spread_mass, MPI_COMM_WORLD);
        on_constrained = Utilities::MPI::max(on_constrained, MPI_COMM_WORLD);
        ifem_tests::check_close(what + ": total force kept",
                                (spread_total - total).norm() / scale,
                                0,
                                1e-12);
        ifem_tests::check_close(what + ": total mass kept",
                                std::abs(spread_mass - total_mass) / total_mass,
                                0,
                                1e-12);
        ifem_tests::check_close(what + ": nothing on constrained DoFs",
                                on_constrained,
                                0,
                                0);
        TrilinosWrappers::MPI::Vector v_owned(fluid.owned, MPI_COMM_WORLD);
        v_owned          = v_random;
        const double lhs = F * v_owned;
        double       rhs = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          rhs += forces[i] * v_a[i];
        ifem_tests::check_close(what + ": <spread f, v> = <f, interpolate v>",
                                std::abs(lhs - rhs) / scale,
                                0,
                                1e-12);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const bool refined : {false, true})
    {
      run<2>({0}, refined);
      run<2>({0, 1}, refined);
      run<3>({0}, refined);
    }

  // a pair that is not two opposite faces of the box
  {
    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    GridGenerator::hyper_cube(tria, 0., 1., true);
    const std::string message = error_of([&]() {
      ifem::make_periodic_box<2>(tria, {{0, 2, 0}}, "Test/Pairs");
    });
    ifem_tests::check("make_periodic_box refuses ids 0, 2 along x: " + message,
                      message.find("Test/Pairs") != std::string::npos);
  }
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "done" << std::endl;
  return ifem_tests::exit_code();
}
