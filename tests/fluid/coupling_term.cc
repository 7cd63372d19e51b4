// NavierStokes::set_coupling_term: a non-local momentum term on groups of
// far-apart velocity DoFs (a hanging node, a Dirichlet DoF and DoFs owned by
// different ranks among them), F_i(u) = -k d_i - c d_i^3 with d_i = u_i -
// mean of the group, whose Jacobian couples DoFs that are not neighbours in
// the finite-element pattern. Checked: (a) the Newton matrix with the term
// against central finite differences of the full residual (tau frozen, so
// the Jacobian is exact), 2d and 3d; (b) a steady solve with the term
// converges quadratically (a Newton loop on assemble() with the exact
// Jacobian from a 5 % perturbation: r_{k+1} <= 100 r_k^2 / r_0) and
// solve_steady() converges with it and pulls the groups together (their spread
// shrinks); (c) the printed values are the same on 1 and 2 ranks (one
// .output); (d) with a Jacobian of the wrong sign the line search does not
// accept an increase of the residual: Newton stops with a SolverFailure
// naming it (`Nonlinear solver/Line search`); (e) the same term with its
// Jacobian split into a diagonal and the rank-one mean part
// (CouplingBlock::low_rank_u/v, on groups of single DoFs, so that the
// pattern holds no group pairs) passes (a) and gives (b)'s solution with
// the direct solver (Woodbury) and with GMRES.
#include <ifem/base/exceptions.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/trilinos_solver.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::fluid;

namespace
{
  // The velocity DoFs (component, point) of a group, found by their
  // support points on every rank and gathered, so that every rank knows
  // every group in the same order on any number of ranks.
  template <int dim>
  std::vector<std::vector<types::global_dof_index>>
  find_groups(
    const NavierStokes<dim>                                             &ns,
    const std::vector<std::vector<std::pair<unsigned int, Point<dim>>>> &where)
  {
    const MPI_Comm                                comm = MPI_COMM_WORLD;
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(ns.get_mapping(),
                                         ns.get_dof_handler(),
                                         support);
    const auto &fe = ns.get_fe();
    // Component of each locally owned DoF.
    std::map<types::global_dof_index, unsigned int> component;
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    for (const auto &cell : ns.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          for (unsigned int k = 0; k < indices.size(); ++k)
            component[indices[k]] = fe.system_to_component_index(k).first;
        }
    std::vector<std::vector<types::global_dof_index>> groups;
    for (const auto &w : where)
      {
        std::vector<types::global_dof_index> g;
        for (const auto &[c, p] : w)
          {
            types::global_dof_index found = 0; // + 1, so 0 = none
            for (const auto &[i, x] : support)
              if (ns.locally_owned_dofs().is_element(i) && component[i] == c
                  && x.distance(p) < 1e-10)
                found = i + 1;
            found = Utilities::MPI::max(found, comm);
            AssertThrow(found > 0, ExcMessage("no DoF at a group point"));
            g.push_back(found - 1);
          }
        groups.push_back(g);
      }
    return groups;
  }

  // F_i = -k d_i - c d_i^3, d_i = u_i - mean_g(u), on each group g; block
  // g is returned by rank g mod n_ranks; coupling_groups() returns on each
  // rank only the groups of its blocks (the fluid gathers them). With
  // low_rank, d F_a / d u_e = -s_a delta_ae + s_a / n (s_a = k + 3 c d_a^2)
  // is returned as 1 x 1 diagonal blocks on single-DoF groups plus the
  // rank-one part U V^T, U = s / n, V = (1, ..., 1).
  template <int dim>
  class GroupSpring : public CouplingTerm<dim>
  {
  public:
    GroupSpring(const std::vector<std::vector<types::global_dof_index>> &g,
                const double                                             k,
                const double                                             c,
                const bool wrong_sign = false,
                const bool low_rank   = false)
        : groups(g)
        , k(k)
        , c(c)
        , sign(wrong_sign ? -1. : 1.)
        , low_rank(low_rank)
        , rank(Utilities::MPI::this_mpi_process(MPI_COMM_WORLD))
        , n_ranks(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD))
    {}

    std::vector<std::vector<types::global_dof_index>>
    coupling_groups() const override
    {
      std::vector<std::vector<types::global_dof_index>> mine;
      for (unsigned int g = 0; g < groups.size(); ++g)
        if (g % n_ranks == rank)
          {
            if (low_rank)
              for (const auto i : groups[g])
                mine.push_back({i});
            else
              mine.push_back(groups[g]);
          }
      return mine;
    }

    void
    blocks(const TrilinosWrappers::MPI::Vector        &u,
           const bool                                  jacobian,
           const std::function<void(CouplingBlock &)> &add) override
    {
      for (unsigned int g = 0; g < groups.size(); ++g)
        if (g % n_ranks == rank)
          {
            const auto        &dofs = groups[g];
            const unsigned int n    = dofs.size();
            double             mean = 0;
            for (const auto i : dofs)
              mean += u[i] / n;
            CouplingBlock b;
            b.dofs = dofs;
            b.force.reinit(n);
            if (jacobian && !low_rank)
              b.jacobian.reinit(n, n);
            if (jacobian && low_rank)
              {
                b.low_rank_u.reinit(n, 1);
                b.low_rank_v.reinit(n, 1);
              }
            for (unsigned int a = 0; a < n; ++a)
              {
                const double d = u[dofs[a]] - mean;
                const double s = sign * (k + 3. * c * d * d);
                b.force(a)     = -k * d - c * d * d * d;
                if (jacobian && !low_rank)
                  for (unsigned int e = 0; e < n; ++e)
                    b.jacobian(a, e) = -s * ((a == e ? 1. : 0.) - 1. / n);
                if (jacobian && low_rank)
                  {
                    b.low_rank_u(a, 0) = s / n;
                    b.low_rank_v(a, 0) = 1.;
                    CouplingBlock diagonal;
                    diagonal.dofs = {dofs[a]};
                    diagonal.force.reinit(1);
                    diagonal.jacobian.reinit(1, 1);
                    diagonal.jacobian(0, 0) = -s;
                    add(diagonal);
                  }
              }
            add(b);
          }
    }

  private:
    const std::vector<std::vector<types::global_dof_index>> groups;
    const double                                            k, c, sign;
    const bool                                              low_rank;
    const unsigned int                                      rank, n_ranks;
  };

  template <int dim>
  NavierStokesParameters
  make_parameters()
  {
    NavierStokesParameters params;
    params.density   = 1.;
    params.viscosity = 0.05;
    ifem_tests::set_unit_box_mesh<dim>(params.mesh,
                                       dim == 2 ? 2 : 1,
                                       0.3,
                                       true);
    params.boundary_conditions
      = ifem_tests::wall_inflow_outflow(dim == 2 ? "0.5*sin(3*x); x*(1-x)"
                                                 : "0.5*sin(3*x); x*(1-x); z*x",
                                        "0.1*y");
    params.body_force       = dim == 2 ? "x; y*y" : "x; y*y; z";
    params.tau_derivative   = NavierStokesParameters::TauDerivative::full;
    params.linear_solver    = NavierStokesParameters::LinearSolver::direct;
    params.newton_tolerance = 1e-11;
    return params;
  }

  // Groups: (component, point); hanging nodes marked H, Dirichlet DoFs D.
  template <int dim>
  std::vector<std::vector<std::pair<unsigned int, Point<dim>>>>
  group_points();

  template <>
  std::vector<std::vector<std::pair<unsigned int, Point<2>>>>
  group_points<2>()
  {
    using P = Point<2>;
    return {{{0, P(0.125, 0.125)},
             {0, P(0.25, 0.125)}, // H
             {0, P(0.75, 0.75)},
             {0, P(1.0, 0.5)}},
            {{1, P(0.5, 0.0)},    // D
             {1, P(0.125, 0.25)}, // H
             {1, P(0.5, 0.5)},
             {1, P(0.75, 0.25)}},
            {{0, P(0.25, 0.75)}, {0, P(0.75, 0.5)}, {0, P(0.75, 0.75)}}};
  }

  template <>
  std::vector<std::vector<std::pair<unsigned int, Point<3>>>>
  group_points<3>()
  {
    using P = Point<3>;
    return {{{0, P(0.25, 0.25, 0.25)},
             {0, P(0.5, 0.25, 0.25)}, // H
             {0, P(1, 0.5, 0.5)},
             {0, P(0.5, 1, 0.5)}},
            {{1, P(0.5, 0, 0.5)},     // D
             {1, P(0.25, 0.5, 0.25)}, // H
             {1, P(0.5, 0.5, 0.5)},
             {1, P(1, 1, 0.5)}},
            {{2, P(0.5, 0.5, 1)},
             {2, P(0, 0.5, 0.5)} /* D */,
             {2, P(1, 0.5, 0.5)}}};
  }

  TrilinosWrappers::MPI::Vector
  ghosted_copy(const TrilinosWrappers::MPI::Vector &v,
               const IndexSet                      &owned,
               const IndexSet                      &relevant)
  {
    TrilinosWrappers::MPI::Vector g(owned, relevant, MPI_COMM_WORLD);
    g = v;
    return g;
  }

  // (a) max over random directions w of |J w - FD(w)| / |J w| on the free
  // rows, at a random state, with the term on and tau frozen.
  template <int dim>
  double
  fd_mismatch(const bool low_rank = false)
  {
    const MPI_Comm    comm = MPI_COMM_WORLD;
    NavierStokes<dim> ns(comm, make_parameters<dim>());
    ns.make_mesh();
    ns.setup();
    ns.set_coupling_term(std::make_shared<GroupSpring<dim>>(
      find_groups<dim>(ns, group_points<dim>()),
      3.,
      20.,
      false,
      low_rank));

    const IndexSet &owned    = ns.locally_owned_dofs();
    const IndexSet &relevant = ns.locally_relevant_dofs();
    // The random numbers by global index, so that 1 and 2 ranks see the
    // same state.
    const auto random_vector
      = [&](const AffineConstraints<double> &c, const unsigned int seed) {
          TrilinosWrappers::MPI::Vector v(owned, comm);
          for (const auto i : owned)
            {
              std::mt19937                           gen(seed * 100003 + i);
              std::uniform_real_distribution<double> rnd(-1., 1.);
              v[i] = rnd(gen);
            }
          v.compress(VectorOperation::insert);
          c.distribute(v);
          return ghosted_copy(v, owned, relevant);
        };
    const TrilinosWrappers::MPI::Vector u
      = random_vector(ns.get_constraints(), 1);
    ns.assemble(u, true, &u);
    // J w (sparse matrix and low-rank part) of every trial before the
    // residual-only assemblies below
    std::vector<TrilinosWrappers::MPI::Vector> directions, products;
    for (unsigned int trial = 0; trial < 3; ++trial)
      {
        // (a named ghosted vector: a move assignment would take its layout)
        const TrilinosWrappers::MPI::Vector w_ghosted
          = random_vector(ns.get_zero_constraints(), 2 + trial);
        directions.emplace_back(owned, comm);
        directions.back() = w_ghosted;
        products.emplace_back(owned, comm);
        ns.jacobian_vmult(products.back(), directions.back());
      }

    const double eps     = 1e-6;
    double       max_rel = 0;
    for (unsigned int trial = 0; trial < 3; ++trial)
      {
        const TrilinosWrappers::MPI::Vector &w  = directions[trial];
        TrilinosWrappers::MPI::Vector       &Jw = products[trial];

        TrilinosWrappers::MPI::Vector up(owned, comm);
        up = u;
        up.add(eps, w);
        ns.assemble(ghosted_copy(up, owned, relevant), false, &u);
        const TrilinosWrappers::MPI::Vector rp = ns.get_system_rhs();
        up                                     = u;
        up.add(-eps, w);
        ns.assemble(ghosted_copy(up, owned, relevant), false, &u);
        TrilinosWrappers::MPI::Vector fd = ns.get_system_rhs();
        // system_rhs = -R
        fd -= rp;
        fd *= 1. / (2. * eps);
        TrilinosWrappers::MPI::Vector diff = Jw;
        diff -= fd;
        for (const auto i : owned)
          if (ns.get_zero_constraints().is_constrained(i))
            {
              diff[i] = 0;
              Jw[i]   = 0;
            }
        diff.compress(VectorOperation::insert);
        Jw.compress(VectorOperation::insert);
        max_rel = std::max(max_rel, diff.l2_norm() / Jw.l2_norm());
      }
    return max_rel;
  }

  // The largest difference within a group of the solution.
  template <int dim>
  double
  spread(const NavierStokes<dim>                                 &ns,
         const std::vector<std::vector<types::global_dof_index>> &groups)
  {
    double s = 0;
    for (const auto &g : groups)
      {
        double lo = 1e300, hi = -1e300;
        for (const auto i : g)
          {
            double v = ns.locally_owned_dofs().is_element(i)
                         ? ns.get_solution()[i]
                         : 0.;
            v        = Utilities::MPI::sum(v, MPI_COMM_WORLD);
            lo       = std::min(lo, v);
            hi       = std::max(hi, v);
          }
        s = std::max(s, hi - lo);
      }
    return s;
  }

  // (b), (c) in 2d.
  void
  steady()
  {
    constexpr int     dim  = 2;
    const MPI_Comm    comm = MPI_COMM_WORLD;
    const bool        root = Utilities::MPI::this_mpi_process(comm) == 0;
    NavierStokes<dim> ns(comm, make_parameters<dim>());
    ns.make_mesh();
    ns.setup();
    const auto groups = find_groups<dim>(ns, group_points<dim>());

    // Without the term, for the comparison.
    const SolveInfo plain        = ns.solve_steady();
    const double    plain_spread = spread(ns, groups);

    // The term on, through solve_steady() (with its line search) from the
    // zero state.
    ns.set_initial_condition(Functions::ZeroFunction<dim>(dim + 1));
    ns.set_coupling_term(std::make_shared<GroupSpring<dim>>(groups, 30., 300.));
    const SolveInfo info      = ns.solve_steady();
    const double    with_term = spread(ns, groups);

    // A plain Newton loop (no line search) on the public operator with the
    // exact Jacobian (tau_derivative = full), from that solution perturbed
    // by 5 % (random by global index, zero on the constrained DoFs),
    // recording the residuals.
    const IndexSet               &owned = ns.locally_owned_dofs();
    TrilinosWrappers::MPI::Vector u(owned, comm), du(owned, comm);
    u                 = ns.get_solution();
    const double size = u.linfty_norm();
    for (const auto i : owned)
      {
        std::mt19937                           gen(7 * 100003 + i);
        std::uniform_real_distribution<double> rnd(-1., 1.);
        du[i] = 0.05 * size * rnd(gen);
      }
    du.compress(VectorOperation::insert);
    ns.get_zero_constraints().distribute(du);
    u += du;
    std::vector<double> residuals;
    for (unsigned int it = 0; it < 12; ++it)
      {
        ns.assemble(ghosted_copy(u, owned, ns.locally_relevant_dofs()), true);
        residuals.push_back(ns.get_system_rhs().l2_norm());
        if (residuals.back() < 1e-12)
          break;
        SolverControl                  control(1, 0);
        TrilinosWrappers::SolverDirect direct(control);
        direct.solve(ns.get_system_matrix(), du, ns.get_system_rhs());
        ns.get_zero_constraints().distribute(du);
        u += du;
      }
    if (root)
      {
        // (to stderr: the round-off tail differs between 1 and 2 ranks)
        std::cerr << "2d steady with the term, Newton residuals:";
        for (const double r : residuals)
          std::cerr << ' ' << std::setprecision(2) << r;
        std::cerr << std::endl;
      }
    // Quadratic: r_{k+1} <= C r_k^2 / r_0 with a modest C over every step
    // above the round-off level (a linear rate 0.1 would give C ~ 1e4 at
    // the end).
    double constant = 0;
    for (unsigned int k = 0; k + 1 < residuals.size(); ++k)
      if (residuals[k + 1] > 1e-13)
        constant = std::max(constant,
                            residuals[k + 1] * residuals[0]
                              / (residuals[k] * residuals[k]));
    ifem_tests::check("Newton with the term converges in <= 6 iterations",
                      residuals.back() < 1e-11 && residuals.size() <= 7);
    ifem_tests::check("Newton with the term is quadratic (r_k+1 r_0 / r_k^2 "
                      "<= "
                        + std::to_string(constant) + ")",
                      constant < 100.);

    TrilinosWrappers::MPI::Vector diff(owned, comm);
    diff = ns.get_solution();
    diff -= u;
    const double difference = diff.linfty_norm() / u.linfty_norm();
    const double u_norm     = u.l2_norm();
    if (root)
      std::cout << std::setprecision(8) << "2d steady: Newton iterations "
                << plain.newton_iterations << " without the term, "
                << info.newton_iterations << " with it; group spread "
                << plain_spread << " without, " << with_term << " with; |u|_2 "
                << u_norm << std::endl;
    ifem_tests::check("solve_steady with the term = the Newton loop",
                      difference < 1e-9);
    ifem_tests::check("the term pulls the groups together",
                      with_term < 0.5 * plain_spread);

    // (d) A Jacobian of the wrong sign on a stiff term gives an ascent
    // direction: the line search must not accept an increase of the
    // residual but stop with a SolverFailure that says so.
    ns.set_coupling_term(
      std::make_shared<GroupSpring<dim>>(groups, 1e4, 0., true));
    std::string message;
    try
      {
        ns.solve_steady();
      }
    catch (const ifem::SolverFailure &e)
      {
        message = e.what();
      }
    if (root)
      std::cerr << "wrong Jacobian: " << message << std::endl;
    ifem_tests::check("a wrong Jacobian stops Newton with the line search "
                      "named",
                      message.find("line search found no decrease")
                        != std::string::npos);

    // Removing the term restores the plain solve.
    ns.set_coupling_term(nullptr);
    ns.set_initial_condition(Functions::ZeroFunction<dim>(dim + 1));
    ns.solve_steady();
    ifem_tests::check_close("spread after removing the term",
                            spread(ns, groups),
                            plain_spread,
                            1e-9);
  }
  // (e) The low-rank form against the dense one in 2d, with the direct
  // solver and with GMRES (ILU).
  void
  low_rank_steady()
  {
    constexpr int  dim  = 2;
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool     root = Utilities::MPI::this_mpi_process(comm) == 0;
    for (const bool gmres : {false, true})
      {
        auto params = make_parameters<dim>();
        if (gmres)
          {
            params.linear_solver  = NavierStokesParameters::LinearSolver::gmres;
            params.preconditioner = NavierStokesParameters::Preconditioner::ilu;
            params.linear_tolerance = 1e-12;
          }
        NavierStokes<dim> ns(comm, params);
        ns.make_mesh();
        ns.setup();
        const auto groups = find_groups<dim>(ns, group_points<dim>());
        std::array<TrilinosWrappers::MPI::Vector, 2> u;
        std::array<unsigned int, 2>                  newton{{0, 0}};
        std::array<double, 2>                        nnz{{0, 0}};
        for (const bool low_rank : {false, true})
          {
            ns.set_initial_condition(Functions::ZeroFunction<dim>(dim + 1));
            ns.set_coupling_term(std::make_shared<GroupSpring<dim>>(groups,
                                                                    30.,
                                                                    300.,
                                                                    false,
                                                                    low_rank));
            newton[low_rank] = ns.solve_steady().newton_iterations;
            nnz[low_rank]    = ns.get_system_matrix().n_nonzero_elements();
            u[low_rank].reinit(ns.locally_owned_dofs(), comm);
            u[low_rank] = ns.get_solution();
          }
        TrilinosWrappers::MPI::Vector diff = u[1];
        diff -= u[0];
        const double      difference = diff.linfty_norm() / u[0].linfty_norm();
        const std::string solver     = gmres ? "GMRES" : "direct";
        if (root)
          std::cout << "2d steady, " << solver << ": Newton iterations dense "
                    << newton[0] << ", low-rank " << newton[1] << std::endl;
        if (root)
          std::cerr << solver << ": |u_low-rank - u_dense| / |u| " << difference
                    << ", nnz " << std::setprecision(8) << nnz[0] << " -> "
                    << nnz[1] << std::endl;
        ifem_tests::check(solver
                            + ": the low-rank form's solution = the "
                              "dense form's",
                          difference < (gmres ? 1e-8 : 1e-10));
        ifem_tests::check(solver
                            + ": the low-rank form's pattern is "
                              "smaller",
                          nnz[1] < nnz[0]);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool   root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const double fd2  = fd_mismatch<2>();
  const double fd3  = fd_mismatch<3>();
  if (root)
    std::cout << "max |J w - FD| / |J w| with the coupling term: 2d "
              << (fd2 < 1e-6 ? "< 1e-6" : std::to_string(fd2)) << ", 3d "
              << (fd3 < 1e-6 ? "< 1e-6" : std::to_string(fd3)) << std::endl;
  ifem_tests::check("2d: Jacobian with the term = FD", fd2 < 1e-6);
  ifem_tests::check("3d: Jacobian with the term = FD", fd3 < 1e-6);
  const double fd2_low = fd_mismatch<2>(true);
  const double fd3_low = fd_mismatch<3>(true);
  if (root)
    std::cout << "the same with the low-rank form: 2d "
              << (fd2_low < 1e-6 ? "< 1e-6" : std::to_string(fd2_low))
              << ", 3d "
              << (fd3_low < 1e-6 ? "< 1e-6" : std::to_string(fd3_low))
              << std::endl;
  ifem_tests::check("2d: low-rank Jacobian with the term = FD", fd2_low < 1e-6);
  ifem_tests::check("3d: low-rank Jacobian with the term = FD", fd3_low < 1e-6);
  steady();
  low_rank_steady();
  return ifem_tests::exit_code();
}
