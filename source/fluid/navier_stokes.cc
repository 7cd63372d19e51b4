// NavierStokes: mesh, DoFs, constraints, the data the caller sets
// (initial condition, forces, extra mass) and the accessors.
#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/fluid/navier_stokes.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      // A dim-component function widened to dim + 1 components (the last,
      // the pressure, zero) as interpolate_boundary_values() wants it.
      template <int dim>
      std::unique_ptr<Function<dim>>
      velocity_function(const std::string &expr, const std::string &name)
      {
        std::string e = expr;
        if (e.empty())
          for (unsigned int d = 0; d < dim; ++d)
            e += d == 0 ? "0" : "; 0";
        // Parsed for its own count first so that the message names dim.
        make_function<dim>(e, dim, name);
        return make_function<dim>(e + "; 0", dim + 1, name);
      }

      // Zeroes the pressure entries of v (locally owned DoFs): an external
      // force or an extra mass acts on the velocity only.
      template <int dim>
      void
      zero_pressure_entries(const DoFHandler<dim>         &dof_handler,
                            const IndexSet                &owned_dofs,
                            TrilinosWrappers::MPI::Vector &v)
      {
        const auto                          &fe = dof_handler.get_fe();
        std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(indices);
              for (unsigned int k = 0; k < indices.size(); ++k)
                if (fe.system_to_component_index(k).first == dim
                    && owned_dofs.is_element(indices[k]))
                  v[indices[k]] = 0;
            }
        v.compress(VectorOperation::insert);
      }
    } // namespace

    template <int dim>
    NavierStokes<dim>::NavierStokes(const MPI_Comm                comm,
                                    const NavierStokesParameters &parameters)
        : comm(comm)
        , params(parameters)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
        , timer(comm, pcout, TimerOutput::never, TimerOutput::wall_times)
        // p4est balances the mesh 2:1 itself; deal.II's smoothing on top of
        // it only needs the vertex level difference.
        , triangulation(comm,
                        Triangulation<dim>::limit_level_difference_at_vertices)
        , mapping(parameters.mapping_degree)
        , fe(FE_Q<dim>(1), dim, FE_Q<dim>(1), 1)
        , dof_handler(triangulation)
    {
      // One function object per boundary condition, in the order of the
      // parameters; the types without a function get a null entry.
      for (const auto &bc : params.boundary_conditions)
        {
          using T = BoundaryCondition::Type;
          if (bc.type == T::dirichlet)
            boundary_functions.push_back(
              velocity_function<dim>(bc.vector_function, bc.name + "Velocity"));
          else if (bc.type == T::traction)
            boundary_functions.push_back(
              make_function<dim>(bc.vector_function.empty()
                                   ? (dim == 2 ? "0;0" : "0;0;0")
                                   : bc.vector_function,
                                 dim,
                                 bc.name + "Traction"));
          else if (bc.type == T::pressure)
            boundary_functions.push_back(
              make_function<dim>(bc.pressure_function,
                                 1,
                                 bc.name + "Pressure"));
          else
            boundary_functions.push_back(nullptr);
        }
      if (!params.body_force.empty())
        body_force
          = make_function<dim>(params.body_force, dim, "Body force/Force");
      if (!params.pressure_point.empty())
        pressure_value = make_function<dim>(params.pressure_value,
                                            1,
                                            "Pressure reference/Value");
    }

    template <int dim>
    NavierStokes<dim>::~NavierStokes()
    {
      dof_handler.clear();
    }

    template <int dim>
    void
    NavierStokes<dim>::make_coarse_mesh()
    {
      // p4est needs the periodic pairs on the coarse mesh, so the mesh is
      // created unrefined and refined in make_mesh().
      MeshParameters coarse         = params.mesh;
      coarse.global_refinements     = 0;
      coarse.local_refinement_boxes = {};
      create_mesh(triangulation, coarse);

      std::vector<
        GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>>
        pairs;
      for (const auto &bc : params.boundary_conditions)
        if (bc.type == BoundaryCondition::Type::periodic)
          GridTools::collect_periodic_faces(triangulation,
                                            bc.ids[0],
                                            bc.periodic_id,
                                            bc.periodic_direction,
                                            pairs);
      if (!pairs.empty())
        triangulation.add_periodicity(pairs);

      const std::vector<types::boundary_id> existing
        = triangulation.get_boundary_ids();
      for (const auto &bc : params.boundary_conditions)
        {
          std::vector<types::boundary_id> ids = bc.ids;
          if (bc.type == BoundaryCondition::Type::periodic)
            ids.push_back(bc.periodic_id);
          for (const auto id : ids)
            if (std::find(existing.begin(), existing.end(), id)
                == existing.end())
              throw InputError(bc.name
                               + "Boundary ids: the mesh has no "
                                 "boundary id "
                               + std::to_string(id));
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::make_mesh()
    {
      TimerOutput::Scope scope(timer, "mesh");
      make_coarse_mesh();
      triangulation.refine_global(params.mesh.global_refinements);
      for (const auto &box : params.mesh.local_refinement_boxes)
        {
          if (box.lower.size() != dim)
            throw InputError("Mesh/Local refinement boxes: a box of "
                             "dimension "
                             + std::to_string(box.lower.size()) + " in "
                             + std::to_string(dim) + "d");
          for (unsigned int level = 0; level < box.levels; ++level)
            {
              for (const auto &cell : triangulation.active_cell_iterators())
                if (cell->is_locally_owned())
                  {
                    const Point<dim> c      = cell->center();
                    bool             inside = true;
                    for (unsigned int d = 0; d < dim; ++d)
                      inside = inside && c[d] >= box.lower[d]
                               && c[d] <= box.upper[d];
                    if (inside)
                      cell->set_refine_flag();
                  }
              triangulation.execute_coarsening_and_refinement();
            }
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::setup_dofs()
    {
      TimerOutput::Scope scope(timer, "setup");
      dof_handler.distribute_dofs(fe);
      if (params.block_preconditioned())
        {
          // Velocity first, pressure second (each rank owns a range of
          // each), so that the block preconditioner takes its blocks as
          // index ranges; inside the velocity block the components stay
          // interleaved per vertex, as ML's amalgamation expects.
          std::vector<unsigned int> velocity_pressure(dim + 1, 0);
          velocity_pressure[dim] = 1;
          DoFRenumbering::component_wise(dof_handler, velocity_pressure);
        }
      owned_dofs    = dof_handler.locally_owned_dofs();
      relevant_dofs = DoFTools::extract_locally_relevant_dofs(dof_handler);

      periodic_dof_faces.clear();
      for (const auto &bc : params.boundary_conditions)
        if (bc.type == BoundaryCondition::Type::periodic)
          GridTools::collect_periodic_faces(dof_handler,
                                            bc.ids[0],
                                            bc.periodic_id,
                                            bc.periodic_direction,
                                            periodic_dof_faces);

      boundary_velocity.clear();
      make_constraints(current_time);

      // The DoF numbering changes: a coupling term's groups are stale. The
      // solvers of the old matrix go before it (see
      // update_coupling_sparsity()).
      coupling_term.reset();
      direct_solver.reset();
      preconditioner.reset();
      block_preconditioner.reset();
      make_sparsity_pattern();
      system_rhs.reinit(owned_dofs, comm);
      solution.reinit(owned_dofs, relevant_dofs, comm);
      old_solution.reinit(owned_dofs, relevant_dofs, comm);
      older_solution.reinit(owned_dofs, relevant_dofs, comm);
      time_derivative.reinit(owned_dofs, relevant_dofs, comm);
      has_external_force = false;
      has_extra_mass     = false;
      jacobian_valid     = false;
      resolvable         = false;
      lumped_mass.clear();
      matrix_free_residual.reset();
      direct_solver.reset();
      preconditioner.reset();
      block_preconditioner.reset();
    }

    template <int dim>
    void
    NavierStokes<dim>::make_constraints(const double t)
    {
      using T = BoundaryCondition::Type;
      const FEValuesExtractors::Vector velocities(0);
      const ComponentMask velocity_mask = fe.component_mask(velocities);

      for (const bool homogeneous : {false, true})
        {
          AffineConstraints<double> &c
            = homogeneous ? zero_constraints : constraints;
          c.clear();
          c.reinit(relevant_dofs);
          DoFTools::make_hanging_node_constraints(dof_handler, c);
          if (!periodic_dof_faces.empty())
            DoFTools::make_periodicity_constraints<dim, dim>(periodic_dof_faces,
                                                             c);
          // No-slip first: a DoF already constrained keeps its first
          // constraint, so walls win over an inflow profile at corners.
          for (const auto &bc : params.boundary_conditions)
            if (bc.type == T::noslip)
              for (const auto id : bc.ids)
                VectorTools::interpolate_boundary_values(
                  mapping,
                  dof_handler,
                  id,
                  Functions::ZeroFunction<dim>(dim + 1),
                  c,
                  velocity_mask);
          add_boundary_velocity_constraints(c, homogeneous);
          for (unsigned int i = 0; i < params.boundary_conditions.size(); ++i)
            {
              const auto &bc = params.boundary_conditions[i];
              if (bc.type != T::dirichlet)
                continue;
              boundary_functions[i]->set_time(t);
              for (const auto id : bc.ids)
                {
                  if (homogeneous)
                    VectorTools::interpolate_boundary_values(
                      mapping,
                      dof_handler,
                      id,
                      Functions::ZeroFunction<dim>(dim + 1),
                      c,
                      velocity_mask);
                  else
                    VectorTools::interpolate_boundary_values(
                      mapping,
                      dof_handler,
                      id,
                      *boundary_functions[i],
                      c,
                      velocity_mask);
                }
            }
          std::set<types::boundary_id> slip_ids;
          for (const auto &bc : params.boundary_conditions)
            if (bc.type == T::slip)
              slip_ids.insert(bc.ids.begin(), bc.ids.end());
          if (!slip_ids.empty())
            VectorTools::compute_no_normal_flux_constraints(dof_handler,
                                                            0,
                                                            slip_ids,
                                                            c,
                                                            mapping);

          if (!params.pressure_point.empty())
            {
              Point<dim> p;
              for (unsigned int d = 0; d < dim; ++d)
                p[d] = params.pressure_point[d];
              double value = 0;
              if (!homogeneous)
                {
                  pressure_value->set_time(t);
                  value = pressure_value->value(p);
                }
              // The pressure DoF at the point; if it is a periodic slave
              // (i = j), its master j is pinned instead, which pins both
              // (pinning nothing left p undetermined: a singular matrix).
              // The DoF is shared by all ranks, so that every rank that
              // sees it pins it, also one that sees only the master.
              bool                    found  = false;
              types::global_dof_index target = numbers::invalid_dof_index;
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (!cell->is_artificial())
                  for (const unsigned int v : cell->vertex_indices())
                    if (cell->vertex(v).distance(p) < 1e-8 * cell->diameter())
                      {
                        types::global_dof_index i
                          = cell->vertex_dof_index(v, dim);
                        found = true;
                        for (unsigned int k = 0; k < dim && c.is_constrained(i);
                             ++k)
                          {
                            const auto *entries = c.get_constraint_entries(i);
                            if (entries == nullptr || entries->size() != 1
                                || (*entries)[0].second != 1.
                                || c.get_inhomogeneity(i) != 0.)
                              break;
                            i = (*entries)[0].first;
                          }
                        target = std::min(target, i);
                      }
              target = Utilities::MPI::min(target, comm);
              if (Utilities::MPI::max(found ? 1 : 0, comm) == 0)
                {
                  std::ostringstream os;
                  os << p;
                  throw InputError("Pressure reference/Point = (" + os.str()
                                   + ") is not a vertex of the mesh");
                }
              bool pinned = false;
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (!cell->is_artificial())
                  for (const unsigned int v : cell->vertex_indices())
                    if (cell->vertex_dof_index(v, dim) == target
                        && c.can_store_line(target))
                      {
                        if (!c.is_constrained(target))
                          {
                            c.add_line(target);
                            c.set_inhomogeneity(target, value);
                          }
                        pinned = pinned
                                 || (c.get_constraint_entries(target)->empty()
                                     && c.get_inhomogeneity(target) == value);
                      }
              if (Utilities::MPI::max(pinned ? 1 : 0, comm) == 0)
                {
                  std::ostringstream os;
                  os << p;
                  throw InputError("Pressure reference/Point = (" + os.str()
                                   + "): the pressure there is already "
                                     "constrained (a hanging node?); choose "
                                     "another vertex");
                }
            }
          c.close();
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::add_boundary_velocity_constraints(
      AffineConstraints<double> &c,
      const bool                 homogeneous) const
    {
      const ComponentMask velocity_mask
        = fe.component_mask(FEValuesExtractors::Vector(0));
      for (const auto &bc : params.boundary_conditions)
        if (bc.type == BoundaryCondition::Type::electro_osmotic)
          for (const auto id : bc.ids)
            {
              // the boundary's velocity DoFs on the non-artificial cells
              std::map<types::global_dof_index, double> dofs;
              VectorTools::interpolate_boundary_values(
                mapping,
                dof_handler,
                id,
                Functions::ZeroFunction<dim>(dim + 1),
                dofs,
                velocity_mask);
              for (const auto &entry : dofs)
                {
                  const types::global_dof_index i = entry.first;
                  if (c.is_constrained(i) || !c.can_store_line(i))
                    continue;
                  c.add_line(i);
                  if (!homogeneous && boundary_velocity.size() > 0)
                    c.set_inhomogeneity(i, boundary_velocity[i]);
                }
            }
    }

    template <int dim>
    void
    NavierStokes<dim>::set_boundary_velocity(
      const TrilinosWrappers::MPI::Vector &velocity)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      owned = velocity;
      boundary_velocity.reinit(owned_dofs, relevant_dofs, comm);
      boundary_velocity = owned;
    }

    template <int dim>
    void
    NavierStokes<dim>::setup()
    {
      current_time = 0;
      current_step = 0;
      setup_dofs();

      std::string v = params.initial_velocity;
      if (v.empty())
        for (unsigned int d = 0; d < dim; ++d)
          v += d == 0 ? "0" : "; 0";
      const auto initial = make_function<dim>(v + ";" + params.initial_pressure,
                                              dim + 1,
                                              "Initial condition");
      set_initial_condition(*initial);
    }

    template <int dim>
    void
    NavierStokes<dim>::set_initial_condition(const Function<dim> &initial)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      VectorTools::interpolate(mapping, dof_handler, initial, owned);
      constraints.distribute(owned);
      solution        = owned;
      old_solution    = owned;
      older_solution  = owned;
      time_derivative = 0;
    }

    template <int dim>
    void
    NavierStokes<dim>::set_external_force(
      const TrilinosWrappers::MPI::Vector &force)
    {
      external_force.reinit(owned_dofs, comm);
      TrilinosWrappers::MPI::Vector f(owned_dofs, comm);
      f = force;
      zero_pressure_entries(dof_handler, owned_dofs, f);
      // Condense: forces on constrained DoFs move to their masters (which
      // may live on another rank), Dirichlet rows carry none. Each DoF is
      // handled by its owner only, so every force is counted once.
      std::vector<types::global_dof_index> one(1);
      Vector<double>                       value(1);
      for (const auto i : owned_dofs)
        {
          one[0]   = i;
          value[0] = f[i];
          if (value[0] != 0.)
            zero_constraints.distribute_local_to_global(value,
                                                        one,
                                                        external_force);
        }
      external_force.compress(VectorOperation::add);
      has_external_force = true;

      if (params.force_in_residual)
        {
          // d_J = f_J / m_J with the lumped mass m_J = int phi_J of the
          // velocity DoFs (computed once per mesh); for a force f_J = int
          // phi_J g of a constant g, d = g exactly, hanging nodes included.
          if (lumped_mass.size() == 0)
            {
              lumped_mass.reinit(owned_dofs, comm);
              const QGauss<dim>                    quadrature(2);
              FEValues<dim>                        fv(mapping,
                               fe,
                               quadrature,
                               update_values | update_JxW_values);
              std::vector<types::global_dof_index> indices(
                fe.n_dofs_per_cell());
              Vector<double> local(fe.n_dofs_per_cell());
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (cell->is_locally_owned())
                  {
                    fv.reinit(cell);
                    local = 0;
                    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                      if (fe.system_to_component_index(i).first < dim)
                        for (unsigned int q = 0; q < quadrature.size(); ++q)
                          local(i) += fv.shape_value(i, q) * fv.JxW(q);
                    cell->get_dof_indices(indices);
                    lumped_mass.add(indices, local);
                  }
              lumped_mass.compress(VectorOperation::add);
            }
          TrilinosWrappers::MPI::Vector d(owned_dofs, comm);
          for (const auto i : owned_dofs)
            if (lumped_mass[i] > 0)
              d[i] = f[i] / lumped_mass[i];
          d.compress(VectorOperation::insert);
          external_force_density.reinit(owned_dofs, relevant_dofs, comm);
          external_force_density = d;
        }
    }

    template <int dim>
    void
    NavierStokes<dim>::clear_external_force()
    {
      has_external_force = false;
    }

    template <int dim>
    void
    NavierStokes<dim>::set_extra_mass(const TrilinosWrappers::MPI::Vector &m)
    {
      if (m.size() == 0 || m.linfty_norm() == 0.)
        {
          if (has_extra_mass)
            jacobian_valid = false;
          has_extra_mass = false;
          extra_mass.clear();
          return;
        }
      extra_mass.reinit(owned_dofs, comm);
      extra_mass = m;
      zero_pressure_entries(dof_handler, owned_dofs, extra_mass);
      has_extra_mass = extra_mass.linfty_norm() != 0.;
      // The Jacobian contains the extra mass (a lagged one may do, see
      // `Jacobian reuse over coupling`).
      if (!(params.jacobian_reuse > 0. && params.jacobian_reuse_over_coupling))
        jacobian_valid = false;
    }

    template <int dim>
    void
    NavierStokes<dim>::set_body_force(std::shared_ptr<Function<dim>> force)
    {
      if (force && force->n_components != dim && force->n_components != dim + 1)
        throw InputError("NavierStokes::set_body_force: the function has "
                         + std::to_string(force->n_components)
                         + " components, expected " + std::to_string(dim));
      body_force = force;
    }

    template <int dim>
    parallel::distributed::Triangulation<dim> &
    NavierStokes<dim>::get_triangulation()
    {
      return triangulation;
    }
    template <int dim>
    const parallel::distributed::Triangulation<dim> &
    NavierStokes<dim>::get_triangulation() const
    {
      return triangulation;
    }
    template <int dim>
    const DoFHandler<dim> &
    NavierStokes<dim>::get_dof_handler() const
    {
      return dof_handler;
    }
    template <int dim>
    const FESystem<dim> &
    NavierStokes<dim>::get_fe() const
    {
      return fe;
    }
    template <int dim>
    const Mapping<dim> &
    NavierStokes<dim>::get_mapping() const
    {
      return mapping;
    }
    template <int dim>
    const AffineConstraints<double> &
    NavierStokes<dim>::get_constraints() const
    {
      return constraints;
    }
    template <int dim>
    const AffineConstraints<double> &
    NavierStokes<dim>::get_zero_constraints() const
    {
      return zero_constraints;
    }
    template <int dim>
    const IndexSet &
    NavierStokes<dim>::locally_owned_dofs() const
    {
      return owned_dofs;
    }
    template <int dim>
    const IndexSet &
    NavierStokes<dim>::locally_relevant_dofs() const
    {
      return relevant_dofs;
    }
    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    NavierStokes<dim>::get_solution() const
    {
      return solution;
    }
    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    NavierStokes<dim>::get_time_derivative() const
    {
      return time_derivative;
    }
    template <int dim>
    void
    NavierStokes<dim>::set_solution(const TrilinosWrappers::MPI::Vector &s)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      owned    = s;
      solution = owned;
    }
    template <int dim>
    void
    NavierStokes<dim>::set_old_solutions(
      const TrilinosWrappers::MPI::Vector &old_s,
      const TrilinosWrappers::MPI::Vector &older_s)
    {
      TrilinosWrappers::MPI::Vector owned(owned_dofs, comm);
      owned          = old_s;
      old_solution   = owned;
      owned          = older_s;
      older_solution = owned;
    }
    template <int dim>
    void
    NavierStokes<dim>::set_time_discretization(const std::array<double, 3> &b,
                                               const double                 dt)
    {
      bdf    = b;
      bdf_dt = dt;
    }
    template <int dim>
    double
    NavierStokes<dim>::time() const
    {
      return current_time;
    }
    template <int dim>
    unsigned int
    NavierStokes<dim>::step_number() const
    {
      return current_step;
    }
    template <int dim>
    double
    NavierStokes<dim>::density() const
    {
      return params.density;
    }
    template <int dim>
    double
    NavierStokes<dim>::viscosity() const
    {
      return params.viscosity;
    }
    template <int dim>
    const NavierStokesParameters &
    NavierStokes<dim>::get_parameters() const
    {
      return params;
    }
    template <int dim>
    TimerOutput &
    NavierStokes<dim>::get_timer()
    {
      return timer;
    }
    template <int dim>
    const TrilinosWrappers::SparseMatrix &
    NavierStokes<dim>::get_system_matrix() const
    {
      return system_matrix;
    }
    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    NavierStokes<dim>::get_system_rhs() const
    {
      return system_rhs;
    }

    template class NavierStokes<2>;
    template class NavierStokes<3>;
  } // namespace fluid
} // namespace ifem
