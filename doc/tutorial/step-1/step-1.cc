/*
 * ifem tutorial, step-1: tracers carried by a channel flow.
 *
 * What no .prm offers: we solve a steady plane Poiseuille flow with the
 * stabilized Q1Q1 solver of the library (ifem::fluid::NavierStokes), then
 * carry a column of marker points through it with velocities interpolated
 * by the RKPM delta function of the coupling component
 * (ifem::coupling::Transfer), the same operation that moves an IFEM solid.
 * In this flow a marker released at (x0, y0) moves on the straight line
 * x(t) = x0 + u(y0) t with u(y) = 4 U y (1 - y), so we can measure how
 * accurately the fluid solve and the transfer together move a solid node,
 * and how that error falls as the fluid mesh is refined.
 *
 * The second part writes a force term of its own, `tether`: a harmonic
 * spring that pulls the centroid of a solid toward an anchor point. It is
 * registered under its name, so a .prm (here a string) turns it on in
 * `subsection Interactions` as it would a term of the library, and the
 * FSI driver adds its forces to every coupling scheme's Eq. 13a.
 */

// The fluid solver and its parameters, and the transfer between meshes:
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/parameters.h>
// The FSI driver, the interaction-term interface and its registry:
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/physics/interaction_term.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

using namespace dealii;

namespace step1
{
  constexpr double U = 1.; // the centre-line velocity

  double
  exact_velocity(const double y)
  {
    return 4. * U * y * (1. - y);
  }

  // Solves the channel flow on a mesh of 4n x n cells and moves 9 markers
  // from x = 0.5 for one time unit. Returns the largest distance of a
  // marker from its exact position.
  double
  run(const unsigned int n)
  {
    // The parameters a .prm would set, filled in code. The channel
    // [0, 4] x [0, 1] with colorized boundaries: 0 inflow, 1 outflow,
    // 2 and 3 the walls.
    ifem::fluid::NavierStokesParameters prm;
    prm.density             = 1.;
    prm.viscosity           = 0.1; // Re = 10 on the channel width
    prm.mesh.grid_generator = "subdivided_hyper_rectangle";
    prm.mesh.grid_arguments
      = std::to_string(4 * n) + "," + std::to_string(n) + " : 0,0 : 4,1 : true";
    prm.linear_solver
      = ifem::fluid::NavierStokesParameters::LinearSolver::direct;

    ifem::fluid::BoundaryCondition inflow;
    inflow.type            = ifem::fluid::BoundaryCondition::Type::dirichlet;
    inflow.ids             = {0};
    inflow.vector_function = "4*y*(1-y); 0";
    ifem::fluid::BoundaryCondition walls;
    walls.type = ifem::fluid::BoundaryCondition::Type::noslip;
    walls.ids  = {2, 3};
    // Boundary 1 has no condition: do-nothing outflow.
    prm.boundary_conditions = {inflow, walls};

    ifem::fluid::NavierStokes<2> fluid(MPI_COMM_WORLD, prm);
    fluid.make_mesh();
    fluid.setup();
    const auto info = fluid.solve_steady();

    // The markers: a column at x = 0.5, known on every rank (as the nodes
    // of an IFEM solid are).
    std::vector<Point<2>> markers, start;
    for (unsigned int i = 1; i <= 9; ++i)
      start.emplace_back(0.5, 0.1 * i);
    markers = start;

    // The RKPM transfer with the default dilation. reinit() locates the
    // points in the fluid mesh; the later calls reuse that search.
    ifem::coupling::Transfer<2> transfer("rkpm", 1.2);
    transfer.reinit(fluid.get_dof_handler(),
                    fluid.get_zero_constraints(),
                    markers);

    // Heun's method in time: the velocity field does not change along a
    // path here, so all of the error is the fluid's and the transfer's.
    const double              dt = 0.05;
    std::vector<Tensor<1, 2>> v0, v1;
    std::vector<Point<2>>     predicted(markers.size());
    for (unsigned int step = 0; step < 20; ++step)
      {
        transfer.reinit(fluid.get_dof_handler(),
                        fluid.get_zero_constraints(),
                        markers);
        transfer.interpolate(fluid.get_solution(), v0);
        for (unsigned int i = 0; i < markers.size(); ++i)
          predicted[i] = markers[i] + dt * v0[i];
        transfer.reinit(fluid.get_dof_handler(),
                        fluid.get_zero_constraints(),
                        predicted);
        transfer.interpolate(fluid.get_solution(), v1);
        for (unsigned int i = 0; i < markers.size(); ++i)
          markers[i] += 0.5 * dt * (v0[i] + v1[i]);
      }

    double max_error = 0;
    for (unsigned int i = 0; i < markers.size(); ++i)
      {
        const Point<2> exact(start[i][0] + exact_velocity(start[i][1]) * 1.,
                             start[i][1]);
        max_error = std::max(max_error, markers[i].distance(exact));
      }
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << std::setw(4) << n << std::setw(8)
                << fluid.get_dof_handler().n_dofs() << std::setw(8)
                << info.newton_iterations << std::setw(14) << std::scientific
                << std::setprecision(3) << max_error << std::defaultfloat
                << std::endl;
    return max_error;
  }

  // A force term: Phi = k/2 |c - A|^2 for the centroid c = (1/N) sum_a x_a
  // of one solid's N nodes and an anchor A. Its nodal forces are
  // f_a = -dPhi/dx_a = -k (c - A) / N, exactly the derivative of the energy
  // it returns, as InteractionTerm asks of a term with an energy.
  template <int dim>
  class TetherTerm : public ifem::physics::InteractionTerm<dim>
  {
  public:
    // Its entries, in `subsection Interactions/tether`.
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Solid",
                        "",
                        Patterns::Anything(),
                        "The solid (a name of FSI/Solids) to tether.");
      prm.declare_entry("Anchor",
                        "",
                        Patterns::Anything(),
                        "A: the point the centroid is pulled to.");
      prm.declare_entry("Stiffness",
                        "0",
                        Patterns::Double(),
                        "k, force per length.");
    }

    // Reads them; bad input is an InputError naming the entry.
    TetherTerm(ParameterHandler &prm, const std::vector<std::string> &solids)
        : stiffness(prm.get_double("Stiffness"))
    {
      const auto it = std::find(solids.begin(), solids.end(), prm.get("Solid"));
      if (it == solids.end())
        throw ifem::InputError("Interactions/tether/Solid: '" + prm.get("Solid")
                               + "' is not one of FSI/Solids");
      solid        = it - solids.begin();
      const auto x = Utilities::split_string_list(prm.get("Anchor"), ',');
      if (x.size() != dim)
        throw ifem::InputError("Interactions/tether/Anchor: give "
                               + std::to_string(dim) + " coordinates");
      for (unsigned int d = 0; d < dim; ++d)
        anchor[d] = Utilities::string_to_double(x[d]);
      if (!(stiffness >= 0))
        throw ifem::InputError("Interactions/tether/Stiffness: must not be "
                               "negative");
    }

    std::string
    name() const override
    {
      return "tether";
    }

    // Called once per force evaluation with every solid; adds to the
    // nodal forces and returns Phi.
    double
    add_nodal_forces(
      const std::vector<ifem::physics::SolidView<dim>> &solids,
      const double,
      std::vector<std::vector<Tensor<1, dim>>> &forces) const override
    {
      const auto    &x = solids[solid].positions;
      Tensor<1, dim> offset; // c - A
      for (const auto &p : x)
        offset += p / double(x.size());
      offset -= anchor;
      for (auto &f : forces[solid])
        f -= stiffness * offset / double(x.size());
      return 0.5 * stiffness * offset.norm_square();
    }

    bool
    has_energy() const override
    {
      return true;
    }

  private:
    unsigned int   solid = 0;
    Tensor<1, dim> anchor;
    double         stiffness;
  };

  // The registry knows the term by this name from the program's start.
  IFEM_REGISTER_FORCE_TERM("tether",
                           "a spring from a solid's centroid to a point",
                           TetherTerm)

  // A disc in a periodic box of still fluid, tethered to an anchor 0.2 to
  // its right: it moves toward the anchor, and the tether's energy falls.
  // Returns whether it did.
  bool
  run_tether()
  {
    const std::string text = R"(
set Problem type = fsi
set Dimension = 2
subsection Physical properties
  set Density = 1
  set Viscosity = 0.05
end
subsection Time stepping
  set Scheme = bdf1
  set Time step = 0.01
  set End time = 0.1
end
subsection Mesh
  set Grid generator = hyper_cube
  set Grid arguments = 0 : 1 : true
  set Global refinements = 4
end
subsection Boundary conditions
  subsection Boundary condition 0
    set Boundary ids = 0
    set Type = periodic
    set Periodic boundary id = 1
    set Periodic direction = 0
  end
  subsection Boundary condition 1
    set Boundary ids = 2
    set Type = periodic
    set Periodic boundary id = 3
    set Periodic direction = 1
  end
end
subsection Pressure reference
  set Point = 0.5, 0.0625
end
subsection Linear solver
  set Method = direct
end
subsection Output
  set Output directory = output-step-1-tether
  set Write fields = false
end
subsection FSI
  set Solids = disc
end
subsection disc
  subsection Mesh
    set Grid generator = hyper_ball
    set Grid arguments = 0.4, 0.5 : 0.12 : false
    set Global refinements = 2
  end
  subsection Solid
    set Material = neo-Hookean
    set Shear modulus = 1
    set Poisson ratio = 0.3
    set Density = 2
  end
end
subsection Interactions
  set Terms = tether
  subsection tether
    set Solid = disc
    set Anchor = 0.6, 0.5
    set Stiffness = 1
  end
end
)";
    // As build/ifem reads a .prm: declare (the text decides which
    // subsections exist), parse, create.
    ParameterHandler prm;
    ifem::declare_top_level_parameters(prm);
    ifem::fsi::FSIProblem<2>::declare_parameters(prm, text);
    ifem::parse_parameters(prm, text, "step-1", {});
    ifem::fsi::FSIProblem<2> problem(prm);
    problem.setup();

    const auto centroid_x = [&]() {
      const auto x = problem.get_solid(0).current_positions();
      double     c = 0;
      for (const auto &p : x)
        c += p[0] / x.size();
      return c;
    };
    const double x0 = centroid_x();
    double       e0 = 0, e = 0;
    while (problem.step_number() < 10)
      {
        problem.do_time_step();
        // Phi of the first (and only) term, at the step's force evaluation
        e = problem.interaction_energy(0);
        if (problem.step_number() == 1)
          e0 = e;
      }
    const double x1 = centroid_x();
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "tether: centroid x " << std::fixed << std::setprecision(5)
                << x0 << " -> " << x1 << ", energy " << std::scientific
                << std::setprecision(3) << e0 << " -> " << e
                << std::defaultfloat << std::endl;
    return x1 > x0 + 1e-4 && e < e0;
  }
} // namespace step1

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      std::cout << "   n    DoFs  Newton  marker error" << std::endl;
      std::vector<double> errors;
      for (const unsigned int n : {4u, 8u, 16u})
        errors.push_back(step1::run(n));
      // Q1 velocity and a linearly reproducing kernel: second order.
      const double rate = std::log2(errors[1] / errors[2]);
      std::cout << "observed order " << std::setprecision(2) << rate
                << std::endl;
      if (!(rate > 1.5))
        {
          std::cerr << "step-1: the marker error does not converge at "
                       "second order"
                    << std::endl;
          return 1;
        }
      if (!step1::run_tether())
        {
          std::cerr << "step-1: the tethered disc did not move toward its "
                       "anchor"
                    << std::endl;
          return 1;
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "step-1: " << e.what() << std::endl;
      return 2;
    }
  return 0;
}
