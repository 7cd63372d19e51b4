#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/base/statistics.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/monitors.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/fsi/implicit_elasticity.h>
#include <ifem/physics/force_term.h>
#include <ifem/physics/wall_repulsion.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <set>
#include <sstream>

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      /**
       * The solid's nodes in the order of their x DoF in @p dof_order
       * (Solid::rank_independent_dof_order()): entry c is the node written
       * c-th to a checkpoint.
       */
      template <int dim>
      std::vector<unsigned int>
      rank_independent_node_order(
        const solid::Solid<dim>                    &solid,
        const std::vector<types::global_dof_index> &dof_order)
      {
        const auto               &node_dofs = solid.node_dof_indices();
        std::vector<unsigned int> nodes(node_dofs.size());
        std::iota(nodes.begin(), nodes.end(), 0u);
        std::sort(nodes.begin(),
                  nodes.end(),
                  [&](const unsigned int a, const unsigned int b) {
                    return dof_order[node_dofs[a][0]]
                           < dof_order[node_dofs[b][0]];
                  });
        return nodes;
      }

      std::string
      trim(const std::string &s)
      {
        const auto b = s.find_first_not_of(" \t\n\r");
        const auto e = s.find_last_not_of(" \t\n\r");
        return b == std::string::npos ? "" : s.substr(b, e - b + 1);
      }

      // Top-level subsections a solid may not be named after: its
      // subsection would merge with theirs.
      const std::set<std::string> reserved_names = {"Physical properties",
                                                    "Mesh",
                                                    "Boundary conditions",
                                                    "Pressure reference",
                                                    "Body force",
                                                    "Initial condition",
                                                    "Stabilization",
                                                    "Nonlinear solver",
                                                    "Linear solver",
                                                    "Time stepping",
                                                    "Output",
                                                    "Monitors",
                                                    "Coupling",
                                                    "FSI"};

      std::vector<std::string>
      split_names(const std::string &list)
      {
        std::vector<std::string> names;
        for (const auto &n : Utilities::split_string_list(list, ','))
          if (!trim(n).empty())
            names.push_back(trim(n));
        return names;
      }

      // The names in `FSI/Solids` of a parameter file's text; everything
      // else in the text is skipped.
      std::vector<std::string>
      solid_names_in_text(const std::string &text)
      {
        ParameterHandler peek;
        peek.enter_subsection("FSI");
        peek.declare_entry("Solids", "", Patterns::Anything());
        peek.leave_subsection();
        try
          {
            peek.parse_input_from_string(text, "", true);
          }
        catch (...)
          {
            // a syntax error is reported by the strict second pass
          }
        peek.enter_subsection("FSI");
        const std::string list = peek.get("Solids");
        peek.leave_subsection();
        return split_names(list);
      }

      template <int dim>
      double
      max_norm(const std::vector<Tensor<1, dim>> &v)
      {
        double m = 0;
        for (const auto &x : v)
          m = std::max(m, x.norm());
        return m;
      }
    } // namespace

    namespace
    {
      std::string
      scheme_name(const CouplingScheme scheme)
      {
        return scheme == CouplingScheme::explicit_step ? "explicit"
               : scheme == CouplingScheme::subiterated ? "subiterated"
               : scheme == CouplingScheme::implicit    ? "implicit"
                                                       : "semi-implicit";
      }
    } // namespace

    CouplingScheme
    coupling_scheme_from_name(const std::string &name)
    {
      if (name == "explicit")
        return CouplingScheme::explicit_step;
      if (name == "subiterated")
        return CouplingScheme::subiterated;
      if (name == "semi-implicit")
        return CouplingScheme::semi_implicit;
      if (name == "implicit")
        return CouplingScheme::implicit;
      throw InputError("FSI/Coupling scheme: '" + name
                       + "' is not known (explicit | subiterated | "
                         "semi-implicit | implicit)");
    }

    /** Everything the driver keeps per solid. */
    template <int dim>
    struct FSIProblem<dim>::SolidData
    {
      std::string                              name;
      std::unique_ptr<solid::Solid<dim>>       solid;
      std::unique_ptr<coupling::Transfer<dim>> nodes, qpoints;
      /** The DoFs of each node (node order of the solid). */
      std::vector<std::array<types::global_dof_index, dim>> node_dofs;
      /** Components held fixed by the solid's Dirichlet boundaries. */
      std::vector<std::array<bool, dim>> fixed;
      /** v_s^n and v_s^{n-1}. */
      std::vector<Tensor<1, dim>> v, v_old;
      /** The last FSI force (Eq. 13a) and its spread image. */
      std::vector<Tensor<1, dim>>                           force;
      TrilinosWrappers::MPI::Vector                         spread;
      std::vector<std::pair<std::string, Point<dim>>>       monitor_points;
      std::vector<std::unique_ptr<physics::ForceTerm<dim>>> terms;
      double                                                rho      = 1;
      double                                                volume_0 = 0;
      /** Whether any node component is held by a Dirichlet boundary. */
      bool has_fixed = false;
      /**
       * The FSI force on the held components of the last force evaluation:
       * the reaction of the support. It is not spread: the support (e.g.
       * the cylinder a flag is clamped to) takes it, not the fluid.
       */
      Tensor<1, dim> support_force;
      /** int v_s dOmega_0 at the last statistics row (for d/dt of it). */
      Tensor<1, dim> velocity_integral;
      /**
       * semi-implicit: the lumped excess mass (rho_s - rho_f) int N_a
       * dOmega_0 per node (zero on nodes held in every component), its
       * spread image, and the inertia force -sum_J m_J (du/dt)_J it put
       * on the fluid in the last step.
       */
      std::vector<double>           lumped_mass;
      TrilinosWrappers::MPI::Vector spread_mass;
      Tensor<1, dim>                implicit_inertia;
      /** d^{n-1} (the implicit scheme's BDF2 position rule). */
      Vector<double> u_old;
      /** Power of the last step: sum f.v_s and F.v. */
      double power_solid = 0, power_fluid = 0;
    };

    template <int dim>
    void
    FSIProblem<dim>::declare_parameters(ParameterHandler  &prm,
                                        const std::string &prm_text)
    {
      fluid::NavierStokesParameters::declare_parameters(prm);
      OutputParameters::declare_parameters(prm, "output-fsi");
      fluid::Monitors<dim>::declare_parameters(prm);
      coupling::Transfer<dim>::declare_parameters(prm);

      prm.enter_subsection("Output");
      prm.declare_entry("Checkpoint interval",
                        "0",
                        Patterns::Integer(0),
                        "Write a checkpoint (Output directory/checkpoint.*: "
                        "the fluid's mesh and solutions, and in "
                        "checkpoint.fsi every solid's displacement, "
                        "velocities and the statistics row count) every "
                        "n-th time step; 0: never.");
      prm.declare_entry("Restart",
                        "false",
                        Patterns::Bool(),
                        "Continue from the checkpoint in the Output "
                        "directory: statistics.csv is kept up to the "
                        "checkpoint's step and appended from there on.");
      prm.leave_subsection();

      prm.enter_subsection("FSI");
      prm.declare_entry("Solids",
                        "",
                        Patterns::Anything(),
                        "Comma-separated names of the immersed solids; each "
                        "NAME has a subsection NAME with its Mesh and Solid "
                        "entries (as for Problem type = solid).");
      prm.declare_entry("Coupling scheme",
                        "explicit",
                        Patterns::Selection(
                          "explicit|subiterated|semi-implicit|implicit"),
                        "explicit: the semi-explicit IFEM step of the "
                        "paper (Section 2.2); subiterated: the step "
                        "repeated with the force at the new configuration "
                        "and Aitken relaxation of the solid velocity; "
                        "semi-implicit: the explicit step with the solid's "
                        "excess mass (rho_s - rho_f) spread to the fluid "
                        "nodes and carried by the fluid's mass term (no "
                        "lagged inertia force); implicit: semi-implicit "
                        "with the solid's elastic force at the end of the "
                        "step inside the fluid's Newton solve (d^{n+1} by "
                        "the fluid's BDF rule from the interpolated "
                        "velocity; stiff solids at large dt).");
      prm.declare_entry("Position update",
                        "euler",
                        Patterns::Selection("euler|heun"),
                        "explicit: x^{n+1} = x^n + dt v^{n+1}(x^n) (euler, "
                        "the paper's) or with the average of v^{n+1} at x^n "
                        "and at that Euler predictor (heun, second order in "
                        "the kinematics: far smaller area drift of a "
                        "rotating solid).");
      prm.declare_entry("Excess convection",
                        "true",
                        Patterns::Bool(),
                        "semi-implicit and implicit: add the convective "
                        "part (v . grad) v of the solid's acceleration "
                        "(explicit: v^n interpolated at x^n minus at "
                        "x^{n-1}, over dt) to the excess inertia. The "
                        "fluid's mass term carries (rho_s - rho_f) times "
                        "the Eulerian du/dt at the fluid nodes; the solid's "
                        "inertia is its material acceleration, which the "
                        "explicit scheme's (v^n - v^{n-1}) / dt holds. "
                        "false drops the term (ifem before session 8).");
      prm.declare_entry("Refinement levels near solids",
                        "0",
                        Patterns::Integer(0, 10),
                        "Refine the fluid mesh (p4est) this many levels "
                        "beyond its initial finest level in the cells "
                        "within Refinement band of a solid node; 0: off.");
      prm.declare_entry("Refinement interval",
                        "1",
                        Patterns::Integer(0),
                        "Re-do the refinement near the solids (refining "
                        "where they come, coarsening where they left) every "
                        "n-th step; 0: only at the start.");
      prm.declare_entry("Refinement band",
                        "2",
                        Patterns::Double(0.),
                        "The band around the solid nodes that is refined, "
                        "in kernel support radii of the refined cells "
                        "(2 a = 2 c h for rkpm, with c = Coupling/Dilation "
                        "factor), plus half a cell.");
      prm.declare_entry("Wall repulsion stiffness",
                        "0",
                        Patterns::Double(0.),
                        "k of a per-node spring k (1 - g/d) pushing solid "
                        "nodes off the walls of the fluid's bounding box "
                        "(gap g < d = Wall repulsion distance); 0: off.");
      prm.declare_entry("Wall repulsion distance",
                        "0",
                        Patterns::Double(0.),
                        "d of Wall repulsion stiffness; 0: one kernel "
                        "support radius 2 c h of the smallest fluid cell.");
      prm.declare_entry("Force solids",
                        "",
                        Patterns::Anything(),
                        "Names (of Solids) whose hydrodynamic force is added "
                        "to the columns drag, lift (lift_z), cD, cL (cL_z) "
                        "of Monitors/Force boundary ids: the force on a body "
                        "made of those boundaries and these solids (a flag "
                        "clamped to a cylinder). Needs Monitors/Force "
                        "boundary ids.");
      prm.declare_entry("Gravity",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 2, 3),
                        "g; the solids feel (rho_s - rho_f) g (buoyancy "
                        "included). The fluid pressure is the one without "
                        "the hydrostatic part rho_f g.x.");
      prm.declare_entry("Maximum velocity",
                        "1e3",
                        Patterns::Double(0.),
                        "A solid node faster than this means the coupling "
                        "has blown up: the run stops.");
      prm.declare_entry("Sub-iteration tolerance",
                        "1e-6",
                        Patterns::Double(0.),
                        "subiterated: stop when max |v_interpolated - v| <= "
                        "tol max |v_interpolated| + absolute tolerance.");
      prm.declare_entry("Sub-iteration absolute tolerance",
                        "1e-10",
                        Patterns::Double(0.),
                        "subiterated: see Sub-iteration tolerance.");
      prm.declare_entry("Max sub-iterations",
                        "50",
                        Patterns::Integer(1),
                        "subiterated: per time step.");
      prm.declare_entry("Initial relaxation",
                        "0.5",
                        Patterns::Double(0., 1.),
                        "subiterated: Aitken's first relaxation factor.");
      prm.leave_subsection();

      for (const auto &name : solid_names_in_text(prm_text))
        {
          if (reserved_names.count(name))
            throw InputError("FSI/Solids: '" + name
                             + "' is the name of a top-level subsection; "
                               "choose another name for the solid");
          prm.enter_subsection(name);
          solid::Solid<dim>::declare_parameters(prm);
          prm.leave_subsection();
        }
    }

    template <int dim>
    FSIProblem<dim>::FSIProblem(ParameterHandler &prm)
        : prm(prm)
        , comm(MPI_COMM_WORLD)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
        // rank 0's times: the MPI-aware TimerOutput would print a warning
        // when a failure ends the run by an exception
        , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    {
      wall_start = MPI_Wtime();
      fluid_params.parse_parameters(prm, dim);
      if (fluid_params.time.is_steady())
        throw InputError("Time stepping/Scheme: an FSI run needs bdf1 or "
                         "bdf2, not steady");
      output.parse_parameters(prm);
      prm.enter_subsection("Output");
      checkpoint_interval = prm.get_integer("Checkpoint interval");
      restart             = prm.get_bool("Restart");
      prm.leave_subsection();
      monitors = std::make_unique<fluid::Monitors<dim>>();
      monitors->parse_parameters(prm);

      prm.enter_subsection("FSI");
      const auto names       = split_names(prm.get("Solids"));
      const auto force_names = split_names(prm.get("Force solids"));
      scheme            = coupling_scheme_from_name(prm.get("Coupling scheme"));
      heun_update       = prm.get("Position update") == "heun";
      excess_convection = prm.get_bool("Excess convection");
      {
        const auto g = Utilities::string_to_double(
          Utilities::split_string_list(prm.get("Gravity"), ','));
        if (g.size() < dim)
          throw InputError("FSI/Gravity: needs " + std::to_string(dim)
                           + " components");
        if (dim == 2 && g.size() == 3 && g[2] != 0.)
          throw InputError("FSI/Gravity: a 2d run cannot have a z component");
        for (unsigned int d = 0; d < dim; ++d)
          gravity[d] = g[d];
      }
      max_velocity           = prm.get_double("Maximum velocity");
      subiteration_tolerance = prm.get_double("Sub-iteration tolerance");
      const double abs_tol = prm.get_double("Sub-iteration absolute tolerance");
      subiteration_abs_tolerance = abs_tol;
      max_subiterations          = prm.get_integer("Max sub-iterations");
      initial_relaxation         = prm.get_double("Initial relaxation");
      refinement_levels   = prm.get_integer("Refinement levels near solids");
      refinement_interval = prm.get_integer("Refinement interval");
      refinement_band     = prm.get_double("Refinement band");
      wall_stiffness      = prm.get_double("Wall repulsion stiffness");
      wall_distance       = prm.get_double("Wall repulsion distance");
      prm.leave_subsection();
      if (!(initial_relaxation > 0))
        throw InputError("FSI/Initial relaxation must be positive");

      std::set<std::string> seen;
      for (const auto &name : names)
        {
          if (!seen.insert(name).second)
            throw InputError("FSI/Solids: '" + name + "' is named twice");
          auto s  = std::make_unique<SolidData>();
          s->name = name;
          try
            {
              prm.enter_subsection(name);
            }
          catch (...)
            {
              throw InputError("FSI/Solids: no subsection '" + name
                               + "' was declared (a --set of FSI/Solids "
                                 "cannot add solids; name them in the file)");
            }
          try
            {
              // The solid's field files go into a folder of the FSI output.
              prm.enter_subsection("Output");
              prm.set("Output directory", output.directory + "/" + name);
              prm.set("Write fields", output.write_fields);
              prm.leave_subsection();
              s->solid = std::make_unique<solid::Solid<dim>>(prm, comm);

              prm.enter_subsection("Solid");
              s->rho = prm.get_double("Density");
              for (const auto &item :
                   Utilities::split_string_list(prm.get("Monitor points"), ';'))
                {
                  if (trim(item).empty())
                    continue;
                  const auto parts = Utilities::split_string_list(item, ':');
                  const auto x     = Utilities::string_to_double(
                    Utilities::split_string_list(parts[1], ','));
                  Point<dim> p;
                  for (unsigned int d = 0; d < dim; ++d)
                    p[d] = x[d];
                  s->monitor_points.emplace_back(trim(parts[0]), p);
                }
              // Fixed components: the boundary ids (and masks) of the
              // solid's Dirichlet boundaries. IFEM solids move with the
              // fluid; a clamped part keeps its initial position.
              std::vector<std::pair<types::boundary_id, std::array<bool, dim>>>
                clamps;
              for (const auto &item :
                   Utilities::split_string_list(prm.get("Dirichlet boundaries"),
                                                '|'))
                {
                  if (trim(item).empty())
                    continue;
                  const auto parts = Utilities::split_string_list(item, ':');
                  std::array<bool, dim> mask;
                  mask.fill(parts.size() < 3);
                  if (parts.size() == 3)
                    for (const char c : parts[2])
                      if (c >= 'x' && c < 'x' + dim)
                        mask[c - 'x'] = true;
                  clamps.emplace_back(Utilities::string_to_int(parts[0]), mask);
                }
              prm.leave_subsection();
              prm.leave_subsection();

              // The node -> DoF map is the solid's; the driver adds which
              // components of each node its Dirichlet boundaries hold.
              const auto &dh = s->solid->get_dof_handler();
              const auto &fe = dh.get_fe();
              s->node_dofs   = s->solid->node_dof_indices();
              std::vector<int> node_of_x_dof(dh.n_dofs(), -1);
              for (unsigned int n = 0; n < s->node_dofs.size(); ++n)
                node_of_x_dof[s->node_dofs[n][0]] = n;
              std::array<bool, dim> not_fixed;
              not_fixed.fill(false);
              s->fixed.assign(s->node_dofs.size(), not_fixed);
              std::vector<types::global_dof_index> cd(fe.n_dofs_per_cell());
              for (const auto &cell : dh.active_cell_iterators())
                for (const unsigned int f : cell->face_indices())
                  if (cell->face(f)->at_boundary())
                    for (const auto &clamp : clamps)
                      if (cell->face(f)->boundary_id() == clamp.first)
                        {
                          cell->get_dof_indices(cd);
                          for (unsigned int i = 0; i < cd.size(); ++i)
                            if (fe.system_to_component_index(i).first == 0
                                && fe.has_support_on_face(i, f))
                              for (unsigned int d = 0; d < dim; ++d)
                                if (clamp.second[d])
                                  {
                                    s->fixed[node_of_x_dof[cd[i]]][d] = true;
                                    s->has_fixed                      = true;
                                  }
                        }
            }
          catch (const InputError &e)
            {
              throw InputError(name + "/" + e.what());
            }
          s->nodes = std::make_unique<coupling::Transfer<dim>>(prm);
          s->qpoints
            = std::make_unique<coupling::Transfer<dim>>(prm); // same kernel
          solids.push_back(std::move(s));
        }
      for (const auto &name : force_names)
        {
          unsigned int i = 0;
          while (i < solids.size() && solids[i]->name != name)
            ++i;
          if (i == solids.size())
            throw InputError("FSI/Force solids: '" + name
                             + "' is not one of FSI/Solids");
          if (std::find(force_solids.begin(), force_solids.end(), i)
              != force_solids.end())
            throw InputError("FSI/Force solids: '" + name + "' is named twice");
          force_solids.push_back(i);
        }
      if (!force_solids.empty())
        {
          if (monitors->get_force_boundary_ids().empty())
            throw InputError("FSI/Force solids needs Monitors/Force boundary "
                             "ids (the drag and lift columns it adds to)");
          // the monitors' coefficient scale 2 / (rho U^2 A), as they read it
          prm.enter_subsection("Monitors");
          const double U    = prm.get_double("Reference velocity");
          const auto   area = trim(prm.get("Reference area"));
          const double A    = area.empty() ? prm.get_double("Reference length")
                                           : Utilities::string_to_double(area);
          prm.leave_subsection();
          coefficient_scale = 2. / (fluid_params.density * U * U * A);
        }
      ns = std::make_unique<fluid::NavierStokes<dim>>(comm, fluid_params);
    }

    template <int dim>
    FSIProblem<dim>::~FSIProblem() = default;

    template <int dim>
    fluid::NavierStokes<dim> &
    FSIProblem<dim>::get_fluid()
    {
      return *ns;
    }

    template <int dim>
    unsigned int
    FSIProblem<dim>::n_solids() const
    {
      return solids.size();
    }

    template <int dim>
    solid::Solid<dim> &
    FSIProblem<dim>::get_solid(const unsigned int i)
    {
      AssertIndexRange(i, solids.size());
      return *solids[i]->solid;
    }

    template <int dim>
    const std::string &
    FSIProblem<dim>::solid_name(const unsigned int i) const
    {
      AssertIndexRange(i, solids.size());
      return solids[i]->name;
    }

    template <int dim>
    const std::vector<Tensor<1, dim>> &
    FSIProblem<dim>::solid_velocities(const unsigned int i) const
    {
      AssertIndexRange(i, solids.size());
      return solids[i]->v;
    }

    template <int dim>
    Statistics &
    FSIProblem<dim>::get_statistics()
    {
      return *statistics;
    }

    template <int dim>
    double
    FSIProblem<dim>::time() const
    {
      return ns->time();
    }

    template <int dim>
    unsigned int
    FSIProblem<dim>::step_number() const
    {
      return ns->step_number();
    }

    template <int dim>
    void
    FSIProblem<dim>::add_force_term(
      const unsigned int                       i,
      std::unique_ptr<physics::ForceTerm<dim>> term)
    {
      AssertIndexRange(i, solids.size());
      solids[i]->terms.push_back(std::move(term));
    }

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::fluid_momentum() const
    {
      const auto                 &dh = ns->get_dof_handler();
      const QGauss<dim>           quad(3);
      FEValues<dim>               fv(ns->get_mapping(),
                       dh.get_fe(),
                       quad,
                       update_values | update_JxW_values);
      std::vector<Tensor<1, dim>> u(quad.size());
      Tensor<1, dim>              m;
      for (const auto &cell : dh.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)]
              .get_function_values(ns->get_solution(), u);
            for (unsigned int q = 0; q < quad.size(); ++q)
              m += u[q] * fv.JxW(q);
          }
      return Utilities::MPI::sum(m, comm) * ns->density();
    }

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::solid_excess_momentum(const unsigned int i) const
    {
      const SolidData &s  = *solids[i];
      const auto      &dh = s.solid->get_dof_handler();
      Vector<double>   v(dh.n_dofs());
      for (unsigned int n = 0; n < s.node_dofs.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          v[s.node_dofs[n][d]] = s.v[n][d];
      const Quadrature<dim> &quad = s.solid->quadrature();
      FEValues<dim> fv(dh.get_fe(), quad, update_values | update_JxW_values);
      std::vector<Tensor<1, dim>> vq(quad.size());
      Tensor<1, dim>              m;
      // every rank holds the whole solid: no communication needed
      for (const auto &cell : dh.active_cell_iterators())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)].get_function_values(v, vq);
          for (unsigned int q = 0; q < quad.size(); ++q)
            m += vq[q] * fv.JxW(q);
        }
      return (s.rho - ns->density()) * m;
    }

    template <int dim>
    Tensor<1, dim>
    FSIProblem<dim>::total_momentum() const
    {
      Tensor<1, dim> m = fluid_momentum();
      for (unsigned int i = 0; i < solids.size(); ++i)
        m += solid_excess_momentum(i);
      return m;
    }

    template <int dim>
    std::vector<Point<dim>>
    FSIProblem<dim>::quadrature_positions(const SolidData &s) const
    {
      const auto                 &dh   = s.solid->get_dof_handler();
      const Quadrature<dim>      &quad = s.solid->quadrature();
      FEValues<dim>               fv(dh.get_fe(),
                       quad,
                       update_values | update_quadrature_points);
      std::vector<Tensor<1, dim>> uq(quad.size());
      std::vector<Point<dim>>     x(dh.get_triangulation().n_active_cells()
                                * quad.size());
      for (const auto &cell : dh.active_cell_iterators())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)]
            .get_function_values(s.solid->displacement(), uq);
          for (unsigned int q = 0; q < quad.size(); ++q)
            x[cell->active_cell_index() * quad.size() + q]
              = fv.quadrature_point(q) + uq[q];
        }
      return x;
    }

    template <int dim>
    double
    FSIProblem<dim>::min_jacobian(const SolidData &s) const
    {
      const auto                 &dh   = s.solid->get_dof_handler();
      const Quadrature<dim>      &quad = s.solid->quadrature();
      FEValues<dim>               fv(dh.get_fe(), quad, update_gradients);
      std::vector<Tensor<2, dim>> G(quad.size());
      double                      jmin = std::numeric_limits<double>::max();
      for (const auto &cell : dh.active_cell_iterators())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)]
            .get_function_gradients(s.solid->displacement(), G);
          for (unsigned int q = 0; q < quad.size(); ++q)
            {
              Tensor<2, dim> F = G[q];
              for (unsigned int d = 0; d < dim; ++d)
                F[d][d] += 1.;
              jmin = std::min(jmin, determinant(F));
            }
        }
      return jmin;
    }

    template <int dim>
    void
    FSIProblem<dim>::locate_solids()
    {
      TimerOutput::Scope scope(timer, "coupling: locate solid nodes");
      for (auto &s : solids)
        {
          const auto x = s->solid->current_positions();
          s->nodes->reinit(ns->get_dof_handler(),
                           ns->get_zero_constraints(),
                           x,
                           0);
        }
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    FSIProblem<dim>::compute_fsi_force(SolidData                         &s,
                                       const std::vector<Tensor<1, dim>> &acc)
    {
      const unsigned int n_q = s.solid->quadrature().size();
      TimerOutput::Scope scope(timer, "coupling: gradient at solid points");
      s.qpoints->reinit(ns->get_dof_handler(),
                        ns->get_zero_constraints(),
                        quadrature_positions(s),
                        0);
      std::vector<Tensor<2, dim>> grad;
      s.qpoints->interpolate_gradient(ns->get_solution(), grad);
      const auto grad_v
        = [&grad, n_q](const unsigned int cell,
                       const unsigned int q,
                       const Point<dim> &) { return grad[cell * n_q + q]; };

      std::vector<Tensor<1, dim>> extra;
      if (!s.terms.empty())
        {
          extra.resize(s.v.size());
          const auto                     x = s.solid->current_positions();
          const physics::SolidState<dim> state{s.solid->reference_positions(),
                                               x,
                                               s.v,
                                               ns->time(),
                                               static_cast<unsigned int>(
                                                 &s - solids.front().get())};
          for (const auto &term : s.terms)
            term->add_nodal_forces(state, extra);
        }
      TimerOutput::Scope         solid_scope(timer, "solid: FSI force (13a)");
      const solid::FSIForce<dim> f = s.solid->fsi_force(ns->density(),
                                                        ns->viscosity(),
                                                        gravity,
                                                        acc,
                                                        grad_v,
                                                        extra);
      // The force on a held component is the support's reaction (at a
      // clamped end: the elastic stress that holds the flag to the
      // cylinder). Spread, it would push the fluid next to the clamp with
      // the load the support carries; it belongs to the support.
      std::vector<Tensor<1, dim>> total = f.total;
      s.support_force                   = Tensor<1, dim>();
      for (unsigned int n = 0; n < total.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          if (s.fixed[n][d])
            {
              s.support_force[d] += total[n][d];
              total[n][d] = 0.;
            }
      return total;
    }

    template <int dim>
    void
    FSIProblem<dim>::spread_forces(TrilinosWrappers::MPI::Vector &total)
    {
      TimerOutput::Scope scope(timer, "coupling: spread (13b)");
      total.reinit(ns->locally_owned_dofs(), comm);
      for (auto &s : solids)
        {
          s->spread.reinit(ns->locally_owned_dofs(), comm);
          s->nodes->spread(s->force, s->spread);
          total += s->spread;
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::spread_masses(TrilinosWrappers::MPI::Vector &total)
    {
      TimerOutput::Scope scope(timer, "coupling: spread mass");
      total.reinit(ns->locally_owned_dofs(), comm);
      for (auto &s : solids)
        {
          s->spread_mass.reinit(ns->locally_owned_dofs(), comm);
          s->nodes->spread_scalar(s->lumped_mass, s->spread_mass);
          total += s->spread_mass;
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::interpolate_velocities(
      std::vector<std::vector<Tensor<1, dim>>> &v)
    {
      TimerOutput::Scope scope(timer, "coupling: interpolate (13e)");
      v.resize(solids.size());
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          solids[i]->nodes->interpolate(ns->get_solution(), v[i]);
          for (unsigned int n = 0; n < v[i].size(); ++n)
            for (unsigned int d = 0; d < dim; ++d)
              if (solids[i]->fixed[n][d])
                v[i][n][d] = 0.;
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::set_positions(SolidData                         &s,
                                   const Vector<double>              &u_start,
                                   const std::vector<Tensor<1, dim>> &v,
                                   const double                       dt)
    {
      Vector<double> u = u_start;
      for (unsigned int n = 0; n < s.node_dofs.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          if (!s.fixed[n][d])
            u[s.node_dofs[n][d]] += dt * v[n][d];
      s.solid->set_displacement(u);
      s.solid->set_nodal_velocities(v);
    }

    template <int dim>
    void
    FSIProblem<dim>::check_velocities(
      const SolidData                   &s,
      const std::vector<Tensor<1, dim>> &v) const
    {
      for (unsigned int n = 0; n < v.size(); ++n)
        {
          const double speed = v[n].norm();
          if (!std::isfinite(speed) || speed > max_velocity)
            {
              std::ostringstream os;
              os << "the velocity of solid '" << s.name << "' at node " << n
                 << " (reference "
                 << point_string(s.solid->reference_positions()[n]) << ") is "
                 << speed
                 << (std::isfinite(speed) ? " > FSI/Maximum velocity = " : "")
                 << (std::isfinite(speed) ? std::to_string(max_velocity) : "")
                 << ": the coupling has blown up";
              throw SolverFailure(os.str());
            }
        }
    }

    template <int dim>
    bool
    FSIProblem<dim>::spreads_mass() const
    {
      return scheme == CouplingScheme::semi_implicit
             || scheme == CouplingScheme::implicit;
    }

    namespace
    {
      // f_int of P_s alone (no fluid stress) per node at the displacement
      // @p d, on every rank (the solid mesh is complete everywhere); the
      // implicit scheme moves this part to the end of the step. Returns
      // min J.
      template <int dim>
      double
      elastic_nodal_force(const solid::Solid<dim>     &solid,
                          const Vector<double>        &d,
                          std::vector<Tensor<1, dim>> &f)
      {
        const auto                          &dh = solid.get_dof_handler();
        Vector<double>                       f_all(dh.n_dofs()), f_e;
        std::vector<types::global_dof_index> dofs(
          dh.get_fe().n_dofs_per_cell());
        double jmin = std::numeric_limits<double>::max();
        for (const auto &cell : dh.active_cell_iterators())
          {
            jmin
              = std::min(jmin, solid.elastic_cell_terms(cell, d, f_e, nullptr));
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              f_all[dofs[i]] += f_e[i];
          }
        const auto &nd = solid.node_dof_indices();
        f.resize(nd.size());
        for (unsigned int n = 0; n < nd.size(); ++n)
          for (unsigned int c = 0; c < dim; ++c)
            f[n][c] = f_all[nd[n][c]];
        return jmin;
      }
    } // namespace

    template <int dim>
    void
    FSIProblem<dim>::fail(const std::string &what)
    {
      std::ostringstream os;
      os << "fsi: step " << step_in_progress << " (from t = " << time_n
         << ", dt = " << fluid_params.time.dt
         << ", Coupling scheme = " << scheme_name(scheme) << "): " << what
         << ". ";
      // the two limits of the stability map (doc/fsi.md): added mass
      // (density ratio) and the elastic waves of the explicit internal
      // force (dt below about the solid's node spacing over its wave speed)
      if (scheme == CouplingScheme::explicit_step)
        os << "Try FSI/Coupling scheme = subiterated or semi-implicit "
              "(stable for large density ratios), implicit (also for stiff "
              "solids: explicit and semi-implicit need dt below about the "
              "solid's node spacing over its wave speed sqrt((lambda + 2 G) "
              "/ max(rho_s, rho_f)), see the stability map in doc/fsi.md), "
              "or a smaller Time stepping/Time step.";
      else if (scheme == CouplingScheme::semi_implicit)
        os << "Try FSI/Coupling scheme = implicit (stiff solids: the "
              "elastic force is explicit here and needs dt below about the "
              "solid's node spacing over its wave speed sqrt((lambda + 2 G) "
              "/ max(rho_s, rho_f)), see the stability map in doc/fsi.md), "
              "or a smaller Time stepping/Time step.";
      else if (scheme == CouplingScheme::implicit)
        os << "Try a smaller Time stepping/Time step (the kernel positions "
              "and the fluid stress are lagged) or a finer solid mesh.";
      else
        os << "Try a smaller Time stepping/Time step, a smaller FSI/Initial "
              "relaxation or more FSI/Max sub-iterations.";
      os << " The output holds the solids' last good configuration (t = "
         << time_n << ") and the fluid of the last solve.";
      try
        {
          if (output.write_fields && is_set_up)
            write_output();
        }
      catch (...)
        {
          // the failure message matters more than the output
        }
      throw SolverFailure(os.str());
    }

    template <int dim>
    void
    FSIProblem<dim>::resolve_fluid(const TrilinosWrappers::MPI::Vector &force,
                                   unsigned int                        &newton,
                                   unsigned int                        &linear)
    {
      ns->set_external_force(force);
      const IndexSet               &owned    = ns->locally_owned_dofs();
      const IndexSet               &relevant = ns->locally_relevant_dofs();
      TrilinosWrappers::MPI::Vector present(owned, comm), du(owned, comm);
      TrilinosWrappers::MPI::Vector ghosted(owned, relevant, comm);
      present          = ns->get_solution();
      double tolerance = 0;
      for (unsigned int it = 0;; ++it)
        {
          ghosted = present;
          ns->assemble(ghosted, true);
          const double residual = ns->get_system_rhs().l2_norm();
          if (it == 0)
            tolerance
              = std::max(fluid_params.newton_tolerance,
                         fluid_params.newton_relative_tolerance * residual);
          if (residual <= tolerance)
            break;
          if (it >= fluid_params.newton_max_iterations
              || !std::isfinite(residual))
            {
              // std::to_string's fixed six decimals printed 1e-6 and 1e-9
              // alike as 0.000001 / 0.000000
              std::ostringstream os;
              os << "the fluid Newton iteration of a sub-iteration did not "
                    "converge (residual "
                 << residual << " > tolerance " << tolerance << " after " << it
                 << " iterations)";
              throw SolverFailure(os.str());
            }
          du = 0;
          if (fluid_params.linear_solver
              == fluid::NavierStokesParameters::LinearSolver::direct)
            {
              SolverControl                  control(1, 0);
              TrilinosWrappers::SolverDirect solver(
                control,
                TrilinosWrappers::SolverDirect::AdditionalData(
                  false,
                  fluid_params.direct_solver_type));
              solver.solve(ns->get_system_matrix(), du, ns->get_system_rhs());
            }
          else
            {
              SolverControl control(fluid_params.linear_max_iterations,
                                    fluid_params.linear_tolerance * residual);
              TrilinosWrappers::PreconditionILU ilu;
              ilu.initialize(ns->get_system_matrix(),
                             TrilinosWrappers::PreconditionILU::AdditionalData(
                               fluid_params.ilu_fill));
              TrilinosWrappers::SolverGMRES solver(
                control,
                TrilinosWrappers::SolverGMRES::AdditionalData(
                  false,
                  fluid_params.gmres_restart));
              solver.solve(ns->get_system_matrix(),
                           du,
                           ns->get_system_rhs(),
                           ilu);
              linear += control.last_step();
            }
          ns->get_zero_constraints().distribute(du);
          present += du;
          ++newton;
        }
      ns->set_solution(present);
    }

    template <int dim>
    void
    FSIProblem<dim>::setup()
    {
      output.create_directory();
      write_parameters(prm, output.file("parameters.prm"));
      statistics
        = std::make_unique<Statistics>(comm, output.file("statistics.csv"));
      fluid_record = std::make_unique<PVDRecord>(output.file("solution.pvd"));

      const std::string checkpoint = output.file("checkpoint");
      if (restart)
        {
          ns->load(checkpoint);
          // the field files written so far stay in the fluid's series
          if (output.write_fields && output.interval > 0)
            for (unsigned int k = 0; k <= ns->step_number();
                 k += output.interval)
              {
                const std::string name
                  = "solution-" + Utilities::int_to_string(k, 4) + ".pvtu";
                if (std::filesystem::exists(output.file(name)))
                  fluid_record->add(k * fluid_params.time.dt, name);
              }
        }
      else
        {
          ns->make_mesh();
          ns->setup();
        }
      monitors->check_points(ns->get_mapping(), ns->get_dof_handler());

      component_dofs.clear();
      for (unsigned int d = 0; d < dim; ++d)
        {
          std::vector<bool> mask(dim + 1, false);
          mask[d] = true;
          component_dofs.push_back(
            DoFTools::extract_dofs(ns->get_dof_handler(), ComponentMask(mask)));
        }

      for (auto &s : solids)
        {
          // initial displacement (a pre-deformed solid); its velocity is
          // the fluid's
          s->solid->initialize_dynamics();
          s->volume_0 = s->solid->reference_volume();
          s->u_old    = s->solid->displacement();
          if (spreads_mass())
            {
              // row sums of the consistent mass: int N_a dOmega_0
              const auto            &dh   = s->solid->get_dof_handler();
              const Quadrature<dim> &quad = s->solid->quadrature();
              FEValues<dim>          fv(dh.get_fe(),
                               quad,
                               update_values | update_JxW_values);
              Vector<double>         row_sum(dh.n_dofs());
              std::vector<types::global_dof_index> cd(
                dh.get_fe().n_dofs_per_cell());
              for (const auto &cell : dh.active_cell_iterators())
                {
                  fv.reinit(cell);
                  cell->get_dof_indices(cd);
                  for (unsigned int i = 0; i < cd.size(); ++i)
                    for (unsigned int q = 0; q < quad.size(); ++q)
                      row_sum[cd[i]] += fv.shape_value(i, q) * fv.JxW(q);
                }
              const double drho = std::max(s->rho - ns->density(), 0.);
              s->lumped_mass.assign(s->node_dofs.size(), 0.);
              for (unsigned int n = 0; n < s->node_dofs.size(); ++n)
                {
                  bool all_fixed = true;
                  for (unsigned int d = 0; d < dim; ++d)
                    all_fixed = all_fixed && s->fixed[n][d];
                  // a node held in every component does not move: its mass
                  // is the support's
                  if (!all_fixed)
                    s->lumped_mass[n] = drho * row_sum[s->node_dofs[n][0]];
                }
            }
          if (!(min_jacobian(*s) > 0))
            throw InputError(s->name
                             + "/Solid/Initial displacement inverts "
                               "an element");
        }
      if (!restart)
        base_level = ns->get_triangulation().n_global_levels() - 1;
      if (wall_stiffness > 0)
        {
          const auto  &tria = ns->get_triangulation();
          const double h    = GridTools::minimal_cell_diameter(tria)
                           / std::sqrt(double(dim))
                           / std::pow(2., double(refinement_levels));
          const double d
            = wall_distance > 0
                ? wall_distance
                : 2. * solids.front()->nodes->get_dilation_factor() * h;
          const auto box = GridTools::compute_bounding_box(tria);
          for (auto &s : solids)
            s->terms.push_back(
              std::make_unique<physics::WallRepulsion<dim>>(box,
                                                            wall_stiffness,
                                                            d));
        }
      if (refinement_levels > 0 && !restart)
        {
          // one level per pass; the initial condition is set again on the
          // refined mesh (it may not be representable on the coarse one)
          for (unsigned int l = 0; l < refinement_levels; ++l)
            refine_near_solids(false);
          ns->setup();
          component_dofs.clear();
          for (unsigned int d = 0; d < dim; ++d)
            {
              std::vector<bool> mask(dim + 1, false);
              mask[d] = true;
              component_dofs.push_back(
                DoFTools::extract_dofs(ns->get_dof_handler(),
                                       ComponentMask(mask)));
            }
        }
      try
        {
          locate_solids();
        }
      catch (const InputError &e)
        {
          throw InputError(std::string("FSI: a solid lies (partly) outside "
                                       "the fluid domain at t = 0: ")
                           + e.what());
        }
      std::vector<std::vector<Tensor<1, dim>>> v;
      interpolate_velocities(v);
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          auto &s = *solids[i];
          s.v     = v[i];
          s.v_old = v[i]; // no initial acceleration
          s.solid->set_nodal_velocities(s.v);
          s.force.assign(s.v.size(), Tensor<1, dim>());
          s.spread.reinit(ns->locally_owned_dofs(), comm);
          s.power_solid = s.power_fluid = 0;
        }
      time_derivative.reinit(ns->locally_owned_dofs(),
                             ns->locally_relevant_dofs(),
                             comm);
      if (restart)
        {
          load_solids(checkpoint + ".fsi");
          time_derivative = ns->get_time_derivative();
        }
      is_set_up = true;

      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::cout << "fsi " << dim << "d: fluid "
                    << ns->get_triangulation().n_global_active_cells()
                    << " cells, " << ns->get_dof_handler().n_dofs()
                    << " DoFs; ";
          for (const auto &s : solids)
            std::cout << "solid '" << s->name << "' " << s->solid->n_nodes()
                      << " nodes; ";
          std::cout << Utilities::MPI::n_mpi_processes(comm) << " rank(s), "
                    << scheme_name(scheme) << " coupling" << std::endl;
        }
      if (restart)
        {
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            std::cout << "restart from '" << checkpoint << "' at step "
                      << ns->step_number() << ", t = " << ns->time()
                      << std::endl;
          return;
        }
      record_statistics(0, 0, 0, 0.);
      if (output.write_fields && output.interval > 0)
        write_output();
    }

    template <int dim>
    void
    FSIProblem<dim>::do_time_step()
    {
      Timer        step_timer(comm, true);
      const double dt     = fluid_params.time.dt;
      unsigned int newton = 0, linear = 0, coupling_iterations = 1;
      step_in_progress = ns->step_number() + 1;
      time_n           = ns->time();

      if (refinement_levels > 0 && refinement_interval > 0
          && ns->step_number() > 0
          && ns->step_number() % refinement_interval == 0)
        refine_near_solids(true);

      std::vector<Vector<double>> u_good;
      for (const auto &s : solids)
        u_good.push_back(s->solid->displacement());
      const auto restore_solids = [&]() {
        for (unsigned int i = 0; i < solids.size(); ++i)
          {
            solids[i]->solid->set_displacement(u_good[i]);
            solids[i]->solid->set_nodal_velocities(solids[i]->v);
          }
      };

      TrilinosWrappers::MPI::Vector            force;
      std::vector<std::vector<Tensor<1, dim>>> v_new;
      // Positions after the step, checked (inverted element, outside the
      // fluid domain) before the step is accepted.
      const auto move_and_locate
        = [&](const std::vector<std::vector<Tensor<1, dim>>> &v) {
            for (unsigned int i = 0; i < solids.size(); ++i)
              {
                if (scheme == CouplingScheme::implicit)
                  {
                    // the rule the force used: d_base + c I u
                    solids[i]->solid->set_displacement(
                      elastic_term->displacement(i, v[i]));
                    solids[i]->solid->set_nodal_velocities(v[i]);
                  }
                else
                  set_positions(*solids[i], u_good[i], v[i], dt);
                const double jmin = min_jacobian(*solids[i]);
                if (!(jmin > 0))
                  {
                    restore_solids();
                    fail("an element of solid '" + solids[i]->name
                         + "' inverts (min J = " + std::to_string(jmin) + ")");
                  }
              }
            try
              {
                locate_solids();
              }
            catch (const InputError &e)
              {
                restore_solids();
                locate_solids();
                fail(std::string("a solid left the fluid domain: ") + e.what());
              }
          };

      // the power the solid puts into the fluid, both ways (Eq. 13b is the
      // transpose of 13e at the same positions: they agree where no force
      // lands on a wall)
      const auto compute_power = [&]() {
        TrilinosWrappers::MPI::Vector u_owned(ns->locally_owned_dofs(), comm);
        u_owned = ns->get_solution();
        for (unsigned int i = 0; i < solids.size(); ++i)
          {
            auto &s       = *solids[i];
            s.power_fluid = s.spread * u_owned;
            s.power_solid = 0;
            for (unsigned int n = 0; n < s.force.size(); ++n)
              s.power_solid += s.force[n] * v_new[i][n];
          }
      };

      if (scheme != CouplingScheme::subiterated)
        {
          // Eq. 13a at x^n with a^n = (v^n - v^{n-1}) / dt, grad v^n;
          // semi-implicit: without the inertia, which the fluid's mass term
          // carries through the spread excess mass
          const bool semi = spreads_mass();
          const bool impl = scheme == CouplingScheme::implicit;
          // implicit: f_int(P_s) at x^n, taken out of the explicit force
          std::vector<std::vector<Tensor<1, dim>>> f_el_n(solids.size());
          for (auto &s : solids)
            {
              std::vector<Tensor<1, dim>> acc(s->v.size());
              // a solid lighter than the fluid keeps the lagged inertia: its
              // negative excess mass in the fluid's mass term would leave the
              // fictitious fluid with (nearly) no mass (the fluid's Newton
              // fails at rho_s = 0.1 rho_f)
              if (!semi || s->rho < ns->density())
                for (unsigned int n = 0; n < acc.size(); ++n)
                  acc[n] = (s->v[n] - s->v_old[n]) / dt;
              else if (excess_convection)
                {
                  // The spread excess mass multiplies the Eulerian du/dt
                  // at fixed fluid nodes; the solid's material
                  // acceleration adds (v . grad) v. Here as the change of
                  // the interpolated v^n between x^{n-1} and x^n, so that
                  // it cancels the momentum the moving mass would
                  // otherwise create (tests/fsi/momentum.cc). Without it a
                  // flapping flag's inertia misses a part that grows with
                  // the amplitude squared (doc/fsi_scenes.md, FSI2).
                  std::vector<Tensor<1, dim>> v_here;
                  s->nodes->interpolate(ns->get_solution(), v_here);
                  for (unsigned int n = 0; n < acc.size(); ++n)
                    for (unsigned int d = 0; d < dim; ++d)
                      if (!s->fixed[n][d])
                        acc[n][d] = (v_here[n][d] - s->v[n][d]) / dt;
                }
              try
                {
                  s->force = compute_fsi_force(*s, acc);
                }
              catch (const SolverFailure &e)
                {
                  fail(e.what());
                }
              if (impl)
                {
                  auto &f = f_el_n[&s - solids.data()];
                  elastic_nodal_force(*s->solid, s->solid->displacement(), f);
                  for (unsigned int n = 0; n < f.size(); ++n)
                    for (unsigned int d = 0; d < dim; ++d)
                      if (!s->fixed[n][d])
                        s->force[n][d] += f[n][d];
                }
            }
          spread_forces(force); // Eq. 13b
          ns->set_external_force(force);
          if (impl)
            {
              // d^{n+1} = d_base + c I u^{n+1}: (a0 d^{n+1} + a1 d^n +
              // a2 d^{n-1}) / dt = v^{n+1}, the fluid's BDF rule
              TimerOutput::Scope scope(timer, "coupling: implicit blocks");
              const auto         a
                = fluid_params.time.bdf_coefficients(ns->step_number() + 1);
              if (!elastic_term)
                elastic_term = std::make_shared<ImplicitElasticity<dim>>();
              elastic_term->clear();
              for (auto &s : solids)
                {
                  const Vector<double> &d_n  = s->solid->displacement();
                  Vector<double>        base = d_n;
                  const auto           &nd   = s->node_dofs;
                  for (unsigned int n = 0; n < nd.size(); ++n)
                    for (unsigned int c = 0; c < dim; ++c)
                      if (!s->fixed[n][c])
                        {
                          const auto g = nd[n][c];
                          base[g]
                            = -(a[1] * d_n[g] + a[2] * s->u_old[g]) / a[0];
                        }
                  elastic_term->add_solid(*s->solid,
                                          *s->nodes,
                                          s->fixed,
                                          base,
                                          dt / a[0]);
                }
              ns->set_coupling_term(elastic_term);
            }
          if (semi)
            {
              TrilinosWrappers::MPI::Vector mass;
              spread_masses(mass);
              ns->set_extra_mass(mass);
            }
          try
            {
              TimerOutput::Scope     scope(timer, "fluid: solve (13c-d)");
              const fluid::SolveInfo info = ns->advance(); // Eq. 13c-d
              newton                      = info.newton_iterations;
              linear                      = info.linear_iterations;
            }
          catch (const SolverFailure &e)
            {
              fail(e.what());
            }
          if (semi)
            {
              // the inertia force the extra mass put on the fluid,
              // -sum_J m_J (du/dt)_J: for the statistics' force columns
              const auto &dudt = ns->get_time_derivative();
              for (auto &s : solids)
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    double sum = 0;
                    for (const auto i : component_dofs[d])
                      sum -= s->spread_mass[i] * dudt[i];
                    s->implicit_inertia[d] = Utilities::MPI::sum(sum, comm);
                  }
            }
          interpolate_velocities(v_new); // Eq. 13e, at x^n
          for (unsigned int i = 0; i < solids.size(); ++i)
            try
              {
                check_velocities(*solids[i], v_new[i]);
              }
            catch (const SolverFailure &e)
              {
                fail(e.what());
              }
          if (impl)
            {
              // the force the fluid's Newton converged on: the explicit
              // parts plus -f_int(d^{n+1}); the support's share likewise
              for (unsigned int i = 0; i < solids.size(); ++i)
                {
                  auto                       &s = *solids[i];
                  std::vector<Tensor<1, dim>> f;
                  const double                jmin
                    = elastic_nodal_force(*s.solid,
                                          elastic_term->displacement(i,
                                                                     v_new[i]),
                                          f);
                  if (!(jmin > 0))
                    fail("an element of solid '" + s.name
                         + "' inverts (min J = " + std::to_string(jmin) + ")");
                  for (unsigned int n = 0; n < f.size(); ++n)
                    for (unsigned int d = 0; d < dim; ++d)
                      if (s.fixed[n][d])
                        s.support_force[d] += f_el_n[i][n][d] - f[n][d];
                      else
                        s.force[n][d] -= f[n][d];
                }
              ns->set_coupling_term(nullptr);
              spread_forces(force); // at x^n: what the fluid saw
            }
          compute_power();
          if (heun_update && !impl)
            {
              // Heun's rule on the new fluid field: average the velocity at
              // x^n and at the Euler predictor x^n + dt v. For a rotating
              // solid the Euler update grows the area by (1 + w^2 dt^2) per
              // step; Heun's by 1 + w^4 dt^4 / 4.
              move_and_locate(v_new);
              std::vector<std::vector<Tensor<1, dim>>> v_pred;
              interpolate_velocities(v_pred);
              for (unsigned int i = 0; i < solids.size(); ++i)
                {
                  try
                    {
                      check_velocities(*solids[i], v_pred[i]);
                    }
                  catch (const SolverFailure &e)
                    {
                      restore_solids();
                      fail(e.what());
                    }
                  for (unsigned int n = 0; n < v_new[i].size(); ++n)
                    v_new[i][n] = 0.5 * (v_new[i][n] + v_pred[i][n]);
                }
            }
        }
      else
        {
          // Fixed point on the solid velocity v^{n+1}: positions
          // x^n + dt v, force at those positions with a = (v - v^n) / dt,
          // fluid step, interpolation; Aitken relaxation.
          std::vector<std::vector<Tensor<1, dim>>> v_k(solids.size());
          for (unsigned int i = 0; i < solids.size(); ++i)
            v_k[i] = solids[i]->v;
          std::vector<double> r_old;
          double              omega     = initial_relaxation;
          bool                converged = false;
          for (unsigned int k = 0; k < max_subiterations; ++k)
            {
              coupling_iterations = k + 1;
              move_and_locate(v_k);
              for (unsigned int i = 0; i < solids.size(); ++i)
                {
                  auto                       &s = *solids[i];
                  std::vector<Tensor<1, dim>> acc(s.v.size());
                  for (unsigned int n = 0; n < acc.size(); ++n)
                    acc[n] = (v_k[i][n] - s.v[n]) / dt;
                  try
                    {
                      s.force = compute_fsi_force(s, acc);
                    }
                  catch (const SolverFailure &e)
                    {
                      restore_solids();
                      fail(e.what());
                    }
                }
              spread_forces(force);
              try
                {
                  TimerOutput::Scope scope(timer, "fluid: solve (13c-d)");
                  if (k == 0)
                    {
                      ns->set_external_force(force);
                      const fluid::SolveInfo info = ns->advance();
                      newton += info.newton_iterations;
                      linear += info.linear_iterations;
                      first_solution.reinit(ns->locally_owned_dofs(), comm);
                      first_solution = ns->get_solution();
                    }
                  else
                    resolve_fluid(force, newton, linear);
                }
              catch (const SolverFailure &e)
                {
                  restore_solids();
                  fail(e.what());
                }
              interpolate_velocities(v_new);
              std::vector<double> r;
              double              r_max = 0, v_max = 0;
              for (unsigned int i = 0; i < solids.size(); ++i)
                {
                  try
                    {
                      check_velocities(*solids[i], v_new[i]);
                    }
                  catch (const SolverFailure &e)
                    {
                      restore_solids();
                      fail(e.what());
                    }
                  for (unsigned int n = 0; n < v_new[i].size(); ++n)
                    {
                      const Tensor<1, dim> d = v_new[i][n] - v_k[i][n];
                      r_max                  = std::max(r_max, d.norm());
                      v_max = std::max(v_max, v_new[i][n].norm());
                      for (unsigned int c = 0; c < dim; ++c)
                        r.push_back(d[c]);
                    }
                }
              if (r_max <= subiteration_tolerance * v_max
                             + subiteration_abs_tolerance)
                {
                  converged = true;
                  break;
                }
              if (k > 0)
                {
                  double num = 0, den = 0;
                  for (unsigned int j = 0; j < r.size(); ++j)
                    {
                      num += r_old[j] * (r[j] - r_old[j]);
                      den += (r[j] - r_old[j]) * (r[j] - r_old[j]);
                    }
                  if (den > 0)
                    omega = -omega * num / den;
                }
              unsigned int j = 0;
              for (unsigned int i = 0; i < solids.size(); ++i)
                for (unsigned int n = 0; n < v_k[i].size(); ++n)
                  for (unsigned int c = 0; c < dim; ++c)
                    v_k[i][n][c] += omega * r[j++];
              r_old = r;
            }
          compute_power();
          if (!converged)
            {
              restore_solids();
              fail("the coupling sub-iterations did not converge in "
                   + std::to_string(max_subiterations) + " iterations");
            }
        }

      // x^{n+1} = x^n + dt v^{n+1} (implicit: the BDF rule)
      for (unsigned int i = 0; i < solids.size(); ++i)
        {
          solids[i]->u_old = u_good[i];
          solids[i]->v_old = solids[i]->v;
          solids[i]->v     = v_new[i];
        }
      move_and_locate(v_new);

      // the fluid time derivative for the monitors' variational force
      time_derivative = ns->get_time_derivative();
      if (scheme == CouplingScheme::subiterated && coupling_iterations > 1)
        {
          // advance() computed du/dt of its own (first) solve; the BDF
          // derivative of the converged one differs by a0/dt times the change
          TrilinosWrappers::MPI::Vector dudt(ns->locally_owned_dofs(), comm),
            tmp(ns->locally_owned_dofs(), comm);
          dudt = ns->get_time_derivative();
          tmp  = ns->get_solution();
          tmp -= first_solution;
          dudt.add(fluid_params.time.bdf_coefficients(ns->step_number())[0]
                     / dt,
                   tmp);
          time_derivative = dudt;
        }

      record_statistics(newton,
                        linear,
                        coupling_iterations,
                        step_timer.wall_time());
      const unsigned int step    = ns->step_number();
      const unsigned int n_steps = fluid_params.time.n_steps();
      if (output.write_fields
          && ((output.interval > 0 && step % output.interval == 0)
              || (output.interval == 0 && step == n_steps)))
        write_output();
      if (checkpoint_interval > 0 && step % checkpoint_interval == 0)
        save_checkpoint();
    }

    template <int dim>
    void
    FSIProblem<dim>::refine_near_solids(const bool transfer_state)
    {
      TimerOutput::Scope scope(timer, "fluid: refinement near solids");
      auto              &tria   = ns->get_triangulation();
      const unsigned int target = base_level + refinement_levels;
      double             c      = 2.;
      if (!solids.empty())
        c = 2. * solids.front()->nodes->get_dilation_factor();
      std::vector<std::vector<Point<dim>>> x;
      std::vector<BoundingBox<dim>>        boxes;
      for (const auto &s : solids)
        {
          x.push_back(s->solid->current_positions());
          boxes.emplace_back(x.back());
        }
      // a cell is near a solid if a solid node lies within band kernel
      // radii (of the target level's cell size) plus half the cell
      const auto near = [&](const auto &cell) {
        const double h      = cell->diameter() / std::sqrt(double(dim));
        const double h_fine = h / std::pow(2., double(target) - cell->level());
        const double r = refinement_band * c * h_fine + 0.5 * cell->diameter();
        const Point<dim> centre = cell->center();
        for (unsigned int i = 0; i < x.size(); ++i)
          {
            BoundingBox<dim> b = boxes[i];
            b.extend(r);
            if (!b.point_inside(centre))
              continue;
            for (const auto &p : x[i])
              if (p.distance(centre) < r)
                return true;
          }
        return false;
      };
      bool changed = false;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int level   = cell->level();
            const bool         is_near = near(cell);
            if (is_near && level < target)
              {
                cell->set_refine_flag();
                changed = true;
              }
            else if (!is_near && level > base_level)
              {
                cell->set_coarsen_flag();
                changed = true;
              }
          }
      if (Utilities::MPI::logical_or(changed, comm) == false)
        return;
      if (transfer_state)
        ns->refine_flagged_cells(); // transfers u, u^n, u^{n-1}, du/dt
      else
        {
          tria.prepare_coarsening_and_refinement();
          tria.execute_coarsening_and_refinement();
          return; // setup() follows
        }
      component_dofs.clear();
      for (unsigned int d = 0; d < dim; ++d)
        {
          std::vector<bool> mask(dim + 1, false);
          mask[d] = true;
          component_dofs.push_back(
            DoFTools::extract_dofs(ns->get_dof_handler(), ComponentMask(mask)));
        }
      time_derivative.reinit(ns->locally_owned_dofs(),
                             ns->locally_relevant_dofs(),
                             comm);
      time_derivative = ns->get_time_derivative();
      for (auto &s : solids)
        {
          s->spread.reinit(ns->locally_owned_dofs(), comm);
          s->spread_mass.reinit(ns->locally_owned_dofs(), comm);
        }
      // the transfers notice the new mesh and rebuild their fluid data
      locate_solids();
    }

    template <int dim>
    void
    FSIProblem<dim>::save_checkpoint()
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      const std::string  prefix = output.file("checkpoint");
      // The solids' state first, under a temporary name, moved into place
      // after the fluid's: a run stopped while writing leaves the previous
      // checkpoint's .fsi file or none, never one of another step.
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream out(prefix + ".fsi.tmp");
          out << std::setprecision(17);
          out << "step " << ns->step_number() << "\n"
              << "rows " << statistics->n_rows() << "\n"
              << "outputs " << n_output_files << " " << last_output_step << "\n"
              << "base_level " << base_level << "\n"
              << "solids " << solids.size() << "\n";
          for (const auto &sp : solids)
            {
              const SolidData &sd = *sp;
              const auto      &u  = sd.solid->displacement();
              // The solids' DoFs are numbered by subdomain (parallel::
              // shared): write them, and the nodes, in the solid's
              // rank-independent order, so that another number of ranks
              // can continue the run.
              const auto dof_order = sd.solid->rank_independent_dof_order();
              const auto node_order
                = rank_independent_node_order(*sd.solid, dof_order);
              out << sd.name << " " << u.size() << " " << sd.v.size() << "\n";
              for (const auto *vec : {&u, &sd.u_old})
                {
                  std::vector<double> w(vec->size());
                  for (unsigned int i = 0; i < vec->size(); ++i)
                    w[dof_order[i]] = (*vec)[i];
                  for (const double x : w)
                    out << x << "\n";
                }
              for (const auto *vs : {&sd.v, &sd.v_old})
                for (const unsigned int n : node_order)
                  for (unsigned int d = 0; d < dim; ++d)
                    out << (*vs)[n][d] << "\n";
              for (unsigned int d = 0; d < dim; ++d)
                out << sd.velocity_integral[d] << "\n";
            }
          out << "end\n"
              << "ranks " << Utilities::MPI::n_mpi_processes(comm) << "\n"
              << "order rank-independent\n";
          AssertThrow(out,
                      ExcMessage("fsi: cannot write " + prefix + ".fsi.tmp"));
        }
      ns->save(prefix);
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::filesystem::rename(prefix + ".fsi.tmp", prefix + ".fsi");
      MPI_Barrier(comm);
    }

    template <int dim>
    void
    FSIProblem<dim>::load_solids(const std::string &filename)
    {
      std::ifstream in(filename);
      if (!in)
        throw InputError("Output/Restart: cannot read '" + filename
                         + "' (a run with Output/Checkpoint interval > 0 in "
                           "the same Output directory writes it)");
      const auto bad = [&filename](const std::string &what) {
        return InputError("Output/Restart: '" + filename + "': " + what);
      };
      std::string  key;
      unsigned int step = 0, rows = 0, n = 0;
      in >> key >> step;
      if (key != "step" || step != ns->step_number())
        throw bad("its step " + std::to_string(step)
                  + " is not the fluid checkpoint's "
                  + std::to_string(ns->step_number()));
      in >> key >> rows >> key >> n_output_files >> last_output_step >> key
        >> base_level >> key >> n;
      if (!in || n != solids.size())
        throw bad("it holds " + std::to_string(n) + " solids, FSI/Solids "
                  + std::to_string(solids.size()));
      // Each solid's numbers as written; their layout is known only at the
      // end of the file.
      std::vector<std::vector<double>> written(solids.size());
      for (unsigned int s = 0; s < solids.size(); ++s)
        {
          const SolidData &sd = *solids[s];
          std::string      name;
          unsigned int     n_u = 0, n_v = 0;
          in >> name >> n_u >> n_v;
          const unsigned int n_dofs = sd.solid->displacement().size();
          if (name != sd.name || n_u != n_dofs || n_v != sd.v.size())
            throw bad("solid '" + name + "' (" + std::to_string(n_u)
                      + " DoFs) does not match solid '" + sd.name + "' ("
                      + std::to_string(n_dofs) + " DoFs)");
          written[s].resize(2 * n_u + (2 * n_v + 1) * dim);
          for (double &x : written[s])
            in >> x;
        }
      in >> key;
      if (!in || key != "end")
        throw bad("it is incomplete");
      // The oldest files end at "end", the next ones at "ranks N"; both are
      // in the writing run's DoF order and layout.
      unsigned int n_ranks = 0;
      std::string  order;
      if (in >> key >> n_ranks && key == "ranks")
        in >> key >> order;
      const bool rank_independent
        = key == "order" && order == "rank-independent";
      if (!rank_independent && n_ranks != 0
          && n_ranks != Utilities::MPI::n_mpi_processes(comm))
        throw bad("it was written on " + std::to_string(n_ranks)
                  + " rank(s) without the line 'order rank-independent': "
                    "the solids' vectors are in that run's DoF order, so "
                    "restart it on "
                  + std::to_string(n_ranks) + " rank(s), not "
                  + std::to_string(Utilities::MPI::n_mpi_processes(comm)));
      for (unsigned int s = 0; s < solids.size(); ++s)
        {
          SolidData         &sd  = *solids[s];
          const unsigned int n_u = sd.solid->displacement().size();
          const unsigned int n_v = sd.v.size();
          // Where each field starts: u, u_old, v, v_old, velocity_integral
          // (rank-independent files) or u, v, v_old, velocity_integral,
          // u_old (older ones).
          const std::size_t u_at
            = 0,
            u_old_at = rank_independent ? n_u : n_u + (2 * n_v + 1) * dim,
            v_at     = rank_independent ? 2 * n_u : n_u,
            v_old_at = v_at + n_v * dim, vi_at = v_old_at + n_v * dim;
          const double                        *w = written[s].data();
          std::vector<types::global_dof_index> dof_order(n_u);
          std::vector<unsigned int>            node_order(n_v);
          std::iota(dof_order.begin(), dof_order.end(), 0);
          std::iota(node_order.begin(), node_order.end(), 0u);
          if (rank_independent)
            {
              dof_order  = sd.solid->rank_independent_dof_order();
              node_order = rank_independent_node_order(*sd.solid, dof_order);
            }
          Vector<double> u(n_u);
          sd.u_old.reinit(n_u);
          for (unsigned int i = 0; i < n_u; ++i)
            {
              u[i]        = w[u_at + dof_order[i]];
              sd.u_old[i] = w[u_old_at + dof_order[i]];
            }
          for (unsigned int c = 0; c < n_v; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              {
                sd.v[node_order[c]][d]     = w[v_at + c * dim + d];
                sd.v_old[node_order[c]][d] = w[v_old_at + c * dim + d];
              }
          for (unsigned int d = 0; d < dim; ++d)
            sd.velocity_integral[d] = w[vi_at + d];
          sd.solid->set_displacement(u);
          sd.solid->set_nodal_velocities(sd.v);
        }
      locate_solids();
      // keep the rows up to the checkpoint, drop those a run written past
      // it may have left
      statistics->read(output.file("statistics.csv"));
      statistics->truncate(rows);
    }

    template <int dim>
    void
    FSIProblem<dim>::record_statistics(const unsigned int newton,
                                       const unsigned int linear,
                                       const unsigned int coupling,
                                       const double       wall)
    {
      TimerOutput::Scope scope(timer, "statistics and monitors");
      Statistics        &st = *statistics;
      st.add_value("time", ns->time());
      st.add_value("step", ns->step_number());
      st.add_value("newton_iterations", newton);
      st.add_value("linear_iterations", linear);
      st.add_value("coupling_iterations", coupling);
      st.add_value("wall_time", wall);
      monitors->evaluate(ns->get_mapping(),
                         ns->get_dof_handler(),
                         ns->get_solution(),
                         ns->step_number() > 0 ? &time_derivative : nullptr,
                         ns->density(),
                         ns->viscosity(),
                         st);
      const char *xyz      = "xyz";
      const auto  momentum = total_momentum();
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(std::string("momentum_") + xyz[d], momentum[d]);
      std::vector<Tensor<1, dim>> fluid_force(solids.size());

      for (const auto &sp : solids)
        {
          SolidData     &s  = *sp;
          const auto    &dh = s.solid->get_dof_handler();
          Vector<double> v(dh.n_dofs());
          for (unsigned int n = 0; n < s.node_dofs.size(); ++n)
            for (unsigned int d = 0; d < dim; ++d)
              v[s.node_dofs[n][d]] = s.v[n][d];
          const Quadrature<dim>      &quad = s.solid->quadrature();
          FEValues<dim>               fv(dh.get_fe(),
                           quad,
                           update_values | update_gradients
                             | update_quadrature_points | update_JxW_values);
          std::vector<Tensor<1, dim>> uq(quad.size()), vq(quad.size());
          std::vector<Tensor<2, dim>> G(quad.size());
          double                      V = 0, V0 = 0, kinetic = 0;
          Tensor<1, dim>              centre, mean_v;
          for (const auto &cell : dh.active_cell_iterators())
            {
              fv.reinit(cell);
              fv[FEValuesExtractors::Vector(0)]
                .get_function_values(s.solid->displacement(), uq);
              fv[FEValuesExtractors::Vector(0)]
                .get_function_gradients(s.solid->displacement(), G);
              fv[FEValuesExtractors::Vector(0)].get_function_values(v, vq);
              for (unsigned int q = 0; q < quad.size(); ++q)
                {
                  Tensor<2, dim> F = G[q];
                  for (unsigned int d = 0; d < dim; ++d)
                    F[d][d] += 1.;
                  const double JxW = fv.JxW(q);
                  V0 += JxW;
                  V += determinant(F) * JxW;
                  centre += (fv.quadrature_point(q) + uq[q]) * JxW;
                  mean_v += vq[q] * JxW;
                  kinetic += 0.5 * s.rho * (vq[q] * vq[q]) * JxW;
                }
            }
          // centre of mass and mean velocity: the reference measure is the
          // mass measure of a solid of uniform density
          centre /= V0;
          mean_v /= V0;
          const std::string &N = s.name;
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(N + "_" + xyz[d], centre[d]);
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(N + "_v" + xyz[d], mean_v[d]);
          st.add_value(N + "_volume", V);
          st.add_value(N + "_volume_change", (V - s.volume_0) / s.volume_0);

          Tensor<1, dim> F_fluid, f_solid;
          for (unsigned int d = 0; d < dim; ++d)
            {
              double sum = 0;
              for (const auto i : component_dofs[d])
                sum += s.spread[i];
              F_fluid[d] = Utilities::MPI::sum(sum, comm);
            }
          for (const auto &f : s.force)
            f_solid += f;
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(N + "_force_" + xyz[d], F_fluid[d]);
          st.add_value(N + "_force_balance", (F_fluid - f_solid).norm());
          // The force of the (real) fluid on the solid. The fictitious fluid
          // inside the solid obeys rho_f dv/dt = div sigma_f + f_FSI, so the
          // fluid outside pushes on the solid with
          //   rho_f d/dt int v dOmega - (the solid's force on the fluid),
          // where the latter is the spread force on the free fluid DoFs.
          // The spread force on Dirichlet DoFs is a force of the solid on
          // the wall directly, not through the fluid; the force on held
          // components is the support's (not spread at all).
          const Tensor<1, dim> v_int = mean_v * V0;
          if (ns->step_number() == 0)
            s.velocity_integral = v_int;
          const double dt = ns->step_number() > 0 ? fluid_params.time.dt : 1.;
          // semi-implicit: the solid's force on the fluid includes the
          // inertia the extra mass put into the fluid's mass term
          const Tensor<1, dim> fluid_on_solid
            = ns->density() / dt * (v_int - s.velocity_integral) - F_fluid
              - (spreads_mass() && ns->step_number() > 0 ? s.implicit_inertia
                                                         : Tensor<1, dim>());
          s.velocity_integral              = v_int;
          fluid_force[&sp - solids.data()] = fluid_on_solid;
          for (unsigned int d = 0; d < dim; ++d)
            st.add_value(N + "_fluid_force_" + xyz[d], fluid_on_solid[d]);
          if (s.has_fixed)
            for (unsigned int d = 0; d < dim; ++d)
              st.add_value(N + "_support_force_" + xyz[d], s.support_force[d]);
          st.add_value(N + "_power", s.power_solid);
          st.add_value(N + "_power_mismatch",
                       std::abs(s.power_fluid - s.power_solid));
          st.add_value(N + "_kinetic_energy", kinetic);
          st.add_value(N + "_strain_energy", s.solid->strain_energy());
          for (const auto &m : s.monitor_points)
            {
              const Tensor<1, dim> u = s.solid->point_displacement(m.second);
              for (unsigned int d = 0; d < dim; ++d)
                st.add_value(m.first + "_u" + xyz[d], u[d]);
            }
        }
      if (!force_solids.empty())
        {
          // drag and lift of the body made of the force boundaries and the
          // Force solids: the monitors' wall force plus the fluid's force on
          // those solids (replacing the monitors' columns)
          Tensor<1, dim> F
            = monitors->compute_force(ns->get_mapping(),
                                      ns->get_dof_handler(),
                                      ns->get_solution(),
                                      ns->step_number() > 0 ? &time_derivative
                                                            : nullptr,
                                      ns->density(),
                                      ns->viscosity());
          for (const unsigned int i : force_solids)
            F += fluid_force[i];
          const char *names[3]             = {"drag", "lift", "lift_z"};
          const char *coefficient_names[3] = {"cD", "cL", "cL_z"};
          for (unsigned int d = 0; d < dim; ++d)
            {
              st.add_value(names[d], F[d]);
              st.add_value(coefficient_names[d], coefficient_scale * F[d]);
            }
        }
      st.end_row();

      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::cout << "step " << std::setw(5) << ns->step_number()
                    << "  t = " << std::setw(9) << std::setprecision(5)
                    << ns->time() << "  Newton " << std::setw(2) << newton
                    << "  GMRES " << std::setw(4) << linear;
          if (scheme == CouplingScheme::subiterated)
            std::cout << "  coupling " << std::setw(2) << coupling;
          for (const auto &s : solids)
            std::cout << "  " << s->name << " (" << std::setprecision(5)
                      << st.last_value(s->name + "_x") << ", "
                      << st.last_value(s->name + "_y") << ") dV/V "
                      << std::setprecision(2) << std::scientific
                      << st.last_value(s->name + "_volume_change")
                      << std::defaultfloat;
          std::cout << "  wall " << std::setprecision(3) << wall << " s"
                    << std::endl;
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::write_output()
    {
      const unsigned int step = ns->step_number();
      if (n_output_files > 0 && step == last_output_step)
        return;
      TimerOutput::Scope scope(timer, "output");
      ns->write_output(output.directory, step, *fluid_record);
      for (auto &s : solids)
        s->solid->write_output(step, ns->time());
      ++n_output_files;
      last_output_step = step;
    }

    template <int dim>
    void
    FSIProblem<dim>::run()
    {
      Timer total(comm, true);
      setup();
      const unsigned int n_steps = fluid_params.time.n_steps();
      while (ns->step_number() < n_steps)
        do_time_step();
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::cout << "total wall time " << total.wall_time() << " s"
                  << std::endl;
      timer.print_summary();
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;

    IFEM_REGISTER_PROBLEM_WITH_TEXT(
      "fsi",
      "immersed finite element method: fluid + immersed solids (explicit "
      "or sub-iterated coupling)",
      FSIProblem)
  } // namespace fsi
} // namespace ifem
