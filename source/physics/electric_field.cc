#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/physics/electric_field.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <set>
#include <sstream>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      const std::string section = "Electric field";

      std::string
      entry(const std::string &name)
      {
        return section + "/" + name;
      }

      /**
       * E = -grad phi and |E_rms|^2 of the discrete potential, for the
       * output.
       */
      template <int dim>
      class FieldPostprocessor : public DataPostprocessor<dim>
      {
      public:
        explicit FieldPostprocessor(const unsigned int n_parts)
            : n_parts(n_parts)
        {}

        void
        evaluate_scalar_field(
          const DataPostprocessorInputs::Scalar<dim> &inputs,
          std::vector<Vector<double>> &computed_quantities) const override
        {
          for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
            {
              const Tensor<1, dim> E = -inputs.solution_gradients[q];
              for (unsigned int d = 0; d < dim; ++d)
                computed_quantities[q][d] = E[d];
              computed_quantities[q][dim] = E.norm_square();
            }
        }

        void
        evaluate_vector_field(
          const DataPostprocessorInputs::Vector<dim> &inputs,
          std::vector<Vector<double>> &computed_quantities) const override
        {
          for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
            {
              double E2 = 0.;
              for (unsigned int p = 0; p < 2; ++p)
                {
                  const Tensor<1, dim> E = -inputs.solution_gradients[q][p];
                  for (unsigned int d = 0; d < dim; ++d)
                    computed_quantities[q][p * dim + d] = E[d];
                  E2 += E.norm_square();
                }
              computed_quantities[q][2 * dim] = 0.5 * E2;
            }
        }

        std::vector<std::string>
        get_names() const override
        {
          std::vector<std::string> names;
          for (unsigned int p = 0; p < n_parts; ++p)
            for (unsigned int d = 0; d < dim; ++d)
              names.emplace_back(n_parts == 1 ? "E"
                                              : (p == 0 ? "E_re" : "E_im"));
          names.emplace_back("E2_rms");
          return names;
        }

        std::vector<DataComponentInterpretation::DataComponentInterpretation>
        get_data_component_interpretation() const override
        {
          std::vector<DataComponentInterpretation::DataComponentInterpretation>
            interpretation(
              n_parts * dim,
              DataComponentInterpretation::component_is_part_of_vector);
          interpretation.push_back(
            DataComponentInterpretation::component_is_scalar);
          return interpretation;
        }

        UpdateFlags
        get_needed_update_flags() const override
        {
          return update_gradients;
        }

      private:
        const unsigned int n_parts;
      };
    } // namespace



    template <int dim>
    ElectricField<dim>::ElectricField(const Triangulation<dim> &triangulation,
                                      const Mapping<dim>       &mapping,
                                      const ElectricFieldParameters &parameters)
        : triangulation(triangulation)
        , mapping(mapping)
        , parameters(parameters)
        , n_parts(parameters.mode == ElectricFieldParameters::Mode::ac ? 2 : 1)
        , medium(
            [sigma = parameters.conductivity, eps = parameters.permittivity](
              const typename Triangulation<dim>::active_cell_iterator &) {
              return Medium{sigma, eps};
            })
        , fe(FE_Q<dim>(parameters.degree), n_parts)
        , dof_handler(triangulation)
        , fe_field(FE_Q<dim>(parameters.degree), dim * n_parts)
        , field_dof_handler(triangulation)
        , postprocessor(std::make_unique<FieldPostprocessor<dim>>(n_parts))
    {
      // The signals fire on all ranks, so all ranks set up again together.
      auto &signals = const_cast<Triangulation<dim> &>(triangulation).signals;
      const auto changed = [this]() {
        mesh_changed = true;
        solved       = false;
      };
      connections.emplace_back(signals.any_change.connect(changed));
      connections.emplace_back(signals.mesh_movement.connect(changed));
      connections.emplace_back(
        signals.post_distributed_repartition.connect(changed));
      connections.emplace_back(signals.post_distributed_load.connect(changed));

      // Before any work; solve() checks again with the boundary functions.
      if (!parameters.electrodes.empty())
        check_boundary_ids();
    }



    template <int dim>
    ElectricField<dim>::~ElectricField()
    {
      connections.clear();
      dof_handler.clear();
      field_dof_handler.clear();
    }



    template <int dim>
    void
    ElectricField<dim>::set_medium(const MediumFunction &m)
    {
      medium = m;
      solved = false;
    }



    template <int dim>
    void
    ElectricField<dim>::set_boundary_potential(
      const types::boundary_id                    boundary_id,
      const std::shared_ptr<const Function<dim>> &f)
    {
      AssertThrow(f && f->n_components == n_parts,
                  ExcMessage("the boundary potential needs "
                             + std::to_string(n_parts) + " component(s)"));
      boundary_functions[boundary_id] = f;
      mesh_changed                    = true;
      solved                          = false;
    }



    template <int dim>
    void
    ElectricField<dim>::set_source(
      const std::shared_ptr<const Function<dim>> &f)
    {
      AssertThrow(!f || f->n_components == n_parts,
                  ExcMessage("the source needs " + std::to_string(n_parts)
                             + " component(s)"));
      source = f;
      solved = false;
    }



    template <int dim>
    void
    ElectricField<dim>::check_boundary_ids() const
    {
      std::set<types::boundary_id> local;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              local.insert(face->boundary_id());
      const std::vector<types::boundary_id> all
        = Utilities::MPI::compute_set_union(
          std::vector<types::boundary_id>(local.begin(), local.end()),
          triangulation.get_communicator());
      const std::set<types::boundary_id> on_mesh(all.begin(), all.end());

      std::string ids;
      for (const auto id : on_mesh)
        ids += (ids.empty() ? "" : ", ") + std::to_string(id);
      for (const auto &e : parameters.electrodes)
        if (on_mesh.count(e.boundary_id) == 0)
          throw InputError(entry("Electrodes") + ": the boundary id "
                           + std::to_string(e.boundary_id)
                           + " is not on the mesh (its boundary ids are " + ids
                           + ")");
      for (const auto &b : boundary_functions)
        if (on_mesh.count(b.first) == 0)
          throw InputError(section + ": the boundary id "
                           + std::to_string(b.first)
                           + " of a boundary potential is not on the mesh");
      if (parameters.electrodes.empty() && boundary_functions.empty())
        throw InputError(entry("Electrodes")
                         + " is empty: the potential needs at least one "
                           "electrode");
    }



    template <int dim>
    void
    ElectricField<dim>::setup()
    {
      check_boundary_ids();
      const MPI_Comm comm = triangulation.get_communicator();

      dof_handler.distribute_dofs(fe);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler,
                                              locally_relevant_dofs);

      constraints.clear();
      constraints.reinit(locally_relevant_dofs);
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      for (const auto &e : parameters.electrodes)
        if (boundary_functions.count(e.boundary_id) == 0)
          {
            const double   phase = e.phase_degrees * M_PI / 180.;
            Vector<double> value(n_parts);
            value[0] = e.amplitude * std::cos(phase);
            if (n_parts == 2)
              value[1] = e.amplitude * std::sin(phase);
            VectorTools::interpolate_boundary_values(
              mapping,
              dof_handler,
              e.boundary_id,
              Functions::ConstantFunction<dim>(value),
              constraints);
          }
      for (const auto &b : boundary_functions)
        VectorTools::interpolate_boundary_values(mapping,
                                                 dof_handler,
                                                 b.first,
                                                 *b.second,
                                                 constraints);
      constraints.close();

      {
        DynamicSparsityPattern dsp(locally_relevant_dofs);
        DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
        SparsityTools::distribute_sparsity_pattern(dsp,
                                                   locally_owned_dofs,
                                                   comm,
                                                   locally_relevant_dofs);
        system_matrix.reinit(locally_owned_dofs, locally_owned_dofs, dsp, comm);
      }
      if (n_parts == 2)
        {
          Table<2, DoFTools::Coupling> coupling(2, 2);
          coupling.fill(DoFTools::none);
          coupling(0, 0) = coupling(1, 1) = DoFTools::always;
          DynamicSparsityPattern dsp(locally_relevant_dofs);
          DoFTools::make_sparsity_pattern(dof_handler,
                                          coupling,
                                          dsp,
                                          constraints,
                                          false);
          SparsityTools::distribute_sparsity_pattern(dsp,
                                                     locally_owned_dofs,
                                                     comm,
                                                     locally_relevant_dofs);
          preconditioner_matrix.reinit(locally_owned_dofs,
                                       locally_owned_dofs,
                                       dsp,
                                       comm);
        }
      system_rhs.reinit(locally_owned_dofs, comm);
      solution.reinit(locally_owned_dofs, locally_relevant_dofs, comm);

      // The recovered field and its mass matrix (each component with itself).
      field_dof_handler.distribute_dofs(fe_field);
      const IndexSet field_owned = field_dof_handler.locally_owned_dofs();
      IndexSet       field_relevant;
      DoFTools::extract_locally_relevant_dofs(field_dof_handler,
                                              field_relevant);
      field_constraints.clear();
      field_constraints.reinit(field_relevant);
      DoFTools::make_hanging_node_constraints(field_dof_handler,
                                              field_constraints);
      field_constraints.close();
      {
        const unsigned int           nc = fe_field.n_components();
        Table<2, DoFTools::Coupling> coupling(nc, nc);
        coupling.fill(DoFTools::none);
        for (unsigned int c = 0; c < nc; ++c)
          coupling(c, c) = DoFTools::always;
        DynamicSparsityPattern dsp(field_relevant);
        DoFTools::make_sparsity_pattern(field_dof_handler,
                                        coupling,
                                        dsp,
                                        field_constraints,
                                        false);
        SparsityTools::distribute_sparsity_pattern(dsp,
                                                   field_owned,
                                                   comm,
                                                   field_relevant);
        field_mass_matrix.reinit(field_owned, field_owned, dsp, comm);
      }
      field.reinit(field_owned, field_relevant, comm);
      field_energy_gradient.reinit(field_owned, field_relevant, comm);

      const QGauss<dim>                    quadrature(parameters.degree + 1);
      FEValues<dim>                        fe_values(mapping,
                              fe_field,
                              quadrature,
                              update_values | update_JxW_values);
      const unsigned int                   n = fe_field.n_dofs_per_cell();
      FullMatrix<double>                   cell_matrix(n, n);
      std::vector<types::global_dof_index> dofs(n);
      for (const auto &cell : field_dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell_matrix = 0.;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int ci
                    = fe_field.system_to_component_index(i).first;
                  for (unsigned int j = 0; j < n; ++j)
                    if (fe_field.system_to_component_index(j).first == ci)
                      cell_matrix(i, j) += fe_values.shape_value(i, q)
                                           * fe_values.shape_value(j, q)
                                           * fe_values.JxW(q);
                }
            cell->get_dof_indices(dofs);
            field_constraints.distribute_local_to_global(cell_matrix,
                                                         dofs,
                                                         field_mass_matrix);
          }
      field_mass_matrix.compress(VectorOperation::add);
      mesh_changed = false;
    }



    template <int dim>
    void
    ElectricField<dim>::assemble()
    {
      system_matrix      = 0.;
      system_rhs         = 0.;
      const bool   ac    = n_parts == 2;
      const double omega = parameters.angular_frequency();
      if (ac)
        preconditioner_matrix = 0.;

      const QGauss<dim>  quadrature(parameters.degree + 1);
      FEValues<dim>      fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients
                                | update_quadrature_points | update_JxW_values);
      const unsigned int n = fe.n_dofs_per_cell();
      FullMatrix<double> cell_matrix(n, n), cell_preconditioner(n, n);
      Vector<double>     cell_rhs(n);
      std::vector<types::global_dof_index> dofs(n);
      std::vector<Vector<double>>          source_values(quadrature.size(),
                                                Vector<double>(n_parts));

      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            const Medium m = medium(cell);
            // sigma* = a + j b; the real system is
            // [a -b; b a] (Re, Im) and its AMG is built on [|s| 0; 0 |s|].
            const double a   = m.conductivity;
            const double b   = ac ? omega * m.permittivity : 0.;
            const double abs = std::sqrt(a * a + b * b);
            if (source)
              source->vector_value_list(fe_values.get_quadrature_points(),
                                        source_values);
            cell_matrix         = 0.;
            cell_preconditioner = 0.;
            cell_rhs            = 0.;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  const Tensor<1, dim> grad_i = fe_values.shape_grad(i, q);
                  for (unsigned int j = 0; j < n; ++j)
                    {
                      const unsigned int cj
                        = fe.system_to_component_index(j).first;
                      const double k = grad_i * fe_values.shape_grad(j, q)
                                       * fe_values.JxW(q);
                      if (ci == cj)
                        {
                          cell_matrix(i, j) += a * k;
                          cell_preconditioner(i, j) += abs * k;
                        }
                      else
                        cell_matrix(i, j) += (ci == 0 ? -b : b) * k;
                    }
                  if (source)
                    cell_rhs(i) += source_values[q][ci]
                                   * fe_values.shape_value(i, q)
                                   * fe_values.JxW(q);
                }
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(cell_matrix,
                                                   cell_rhs,
                                                   dofs,
                                                   system_matrix,
                                                   system_rhs);
            if (ac)
              constraints.distribute_local_to_global(cell_preconditioner,
                                                     dofs,
                                                     preconditioner_matrix);
          }
      system_matrix.compress(VectorOperation::add);
      system_rhs.compress(VectorOperation::add);
      if (ac)
        preconditioner_matrix.compress(VectorOperation::add);
    }



    template <int dim>
    void
    ElectricField<dim>::solve_linear_system()
    {
      const MPI_Comm                comm = triangulation.get_communicator();
      TrilinosWrappers::MPI::Vector x(locally_owned_dofs, comm);
      const double                  rhs_norm = system_rhs.l2_norm();
      iterations                             = 0;
      if (rhs_norm > 0.)
        {
          SolverControl control(5000, parameters.tolerance * rhs_norm);
          try
            {
              if (parameters.direct_solver)
                {
                  TrilinosWrappers::SolverDirect solver(control);
                  solver.solve(system_matrix, x, system_rhs);
                }
              else
                {
                  std::vector<std::vector<bool>> constant_modes;
                  DoFTools::extract_constant_modes(dof_handler,
                                                   ComponentMask(n_parts, true),
                                                   constant_modes);
                  TrilinosWrappers::PreconditionAMG::AdditionalData data;
                  data.elliptic              = true;
                  data.higher_order_elements = parameters.degree > 1;
                  data.smoother_sweeps       = 2;
                  data.aggregation_threshold = 0.02;
                  data.constant_modes        = constant_modes;
                  TrilinosWrappers::PreconditionAMG amg;
                  if (n_parts == 1)
                    {
                      amg.initialize(system_matrix, data);
                      SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
                      cg.solve(system_matrix, x, system_rhs, amg);
                    }
                  else
                    {
                      amg.initialize(preconditioner_matrix, data);
                      SolverGMRES<TrilinosWrappers::MPI::Vector> gmres(
                        control,
                        SolverGMRES<
                          TrilinosWrappers::MPI::Vector>::AdditionalData(100));
                      gmres.solve(system_matrix, x, system_rhs, amg);
                    }
                  iterations = control.last_step();
                }
            }
          catch (const SolverControl::NoConvergence &e)
            {
              std::ostringstream os;
              os << section << ": the potential's linear solver did not "
                 << "converge in " << e.last_step << " iterations (residual "
                 << e.last_residual << ", target " << control.tolerance()
                 << "); try Linear solver = direct or a larger Tolerance";
              throw SolverFailure(os.str());
            }
        }
      constraints.distribute(x);
      solution = x;
    }



    namespace
    {
      /**
       * The L2 projection onto the field's space of the values that
       * @p values_at gives at the quadrature points of a cell ([q][c]).
       */
      template <int dim>
      void
      l2_project(const Mapping<dim>                   &mapping,
                 const DoFHandler<dim>                &field_dof_handler,
                 const AffineConstraints<double>      &field_constraints,
                 const TrilinosWrappers::SparseMatrix &mass_matrix,
                 const Quadrature<dim>                &quadrature,
                 const std::function<
                   void(const typename DoFHandler<dim>::active_cell_iterator &,
                        std::vector<Vector<double>> &)> &values_at,
                 TrilinosWrappers::MPI::Vector          &result)
      {
        const auto    &fe    = field_dof_handler.get_fe();
        const MPI_Comm comm  = field_dof_handler.get_communicator();
        const IndexSet owned = field_dof_handler.locally_owned_dofs();
        TrilinosWrappers::MPI::Vector        rhs(owned, comm), x(owned, comm);
        FEValues<dim>                        fe_values(mapping,
                                fe,
                                quadrature,
                                update_values | update_JxW_values);
        const unsigned int                   n = fe.n_dofs_per_cell();
        Vector<double>                       cell_rhs(n);
        std::vector<types::global_dof_index> dofs(n);
        std::vector<Vector<double>>          values(quadrature.size(),
                                           Vector<double>(fe.n_components()));
        for (const auto &cell : field_dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fe_values.reinit(cell);
              values_at(cell, values);
              cell_rhs = 0.;
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                for (unsigned int i = 0; i < n; ++i)
                  cell_rhs(i)
                    += values[q][fe.system_to_component_index(i).first]
                       * fe_values.shape_value(i, q) * fe_values.JxW(q);
              cell->get_dof_indices(dofs);
              field_constraints.distribute_local_to_global(cell_rhs, dofs, rhs);
            }
        rhs.compress(VectorOperation::add);

        const double rhs_norm = rhs.l2_norm();
        if (rhs_norm > 0.)
          {
            SolverControl control(1000, 1e-13 * rhs_norm);
            TrilinosWrappers::PreconditionJacobi    jacobi;
            SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
            jacobi.initialize(mass_matrix);
            try
              {
                cg.solve(mass_matrix, x, rhs, jacobi);
              }
            catch (const SolverControl::NoConvergence &)
              {
                throw SolverFailure(section
                                    + ": the L2 projection of the field did "
                                      "not converge");
              }
          }
        field_constraints.distribute(x);
        result = x;
      }
    } // namespace



    template <int dim>
    void
    ElectricField<dim>::recover_field()
    {
      const QGauss<dim>  quadrature(parameters.degree + 1);
      const unsigned int nq = quadrature.size();

      // E* = P(-grad phi), component p * dim + d for part p.
      FEValues<dim> fe_values_phi(mapping, fe, quadrature, update_gradients);
      std::vector<std::vector<Tensor<1, dim>>> grad_phi(
        nq,
        std::vector<Tensor<1, dim>>(n_parts));
      l2_project<dim>(
        mapping,
        field_dof_handler,
        field_constraints,
        field_mass_matrix,
        quadrature,
        [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
            std::vector<Vector<double>>                          &values) {
          fe_values_phi.reinit(dof_cell(cell, dof_handler));
          fe_values_phi.get_function_gradients(solution, grad_phi);
          for (unsigned int q = 0; q < nq; ++q)
            for (unsigned int c = 0; c < n_parts * dim; ++c)
              values[q][c] = -grad_phi[q][c / dim][c % dim];
        },
        field);

      // G*_p = P(grad |E*_p|^2) = P(2 (grad E*_p)^T E*_p): the cell-wise
      // gradient of E* is only first order at a point; its projection is
      // smoother, like E* is of -grad phi.
      FEValues<dim>               fe_values_field(mapping,
                                    fe_field,
                                    quadrature,
                                    update_values | update_gradients);
      std::vector<Vector<double>> E_star(nq, Vector<double>(n_parts * dim));
      std::vector<std::vector<Tensor<1, dim>>> grad_E_star(
        nq,
        std::vector<Tensor<1, dim>>(n_parts * dim));
      l2_project<dim>(
        mapping,
        field_dof_handler,
        field_constraints,
        field_mass_matrix,
        quadrature,
        [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
            std::vector<Vector<double>>                          &values) {
          fe_values_field.reinit(cell);
          fe_values_field.get_function_values(field, E_star);
          fe_values_field.get_function_gradients(field, grad_E_star);
          for (unsigned int q = 0; q < nq; ++q)
            for (unsigned int p = 0; p < n_parts; ++p)
              for (unsigned int d = 0; d < dim; ++d)
                {
                  double g = 0.;
                  for (unsigned int k = 0; k < dim; ++k)
                    g += 2. * E_star[q][p * dim + k]
                         * grad_E_star[q][p * dim + k][d];
                  values[q][p * dim + d] = g;
                }
        },
        field_energy_gradient);
    }



    template <int dim>
    void
    ElectricField<dim>::solve()
    {
      if (mesh_changed)
        setup();
      assemble();
      solve_linear_system();
      recover_field();
      solved = true;
    }



    template <int dim>
    bool
    ElectricField<dim>::is_solved() const
    {
      return solved;
    }



    template <int dim>
    typename DoFHandler<dim>::active_cell_iterator
    ElectricField<dim>::dof_cell(
      const typename Triangulation<dim>::active_cell_iterator &cell,
      const DoFHandler<dim>                                   &dh) const
    {
      return typename DoFHandler<dim>::active_cell_iterator(&triangulation,
                                                            cell->level(),
                                                            cell->index(),
                                                            &dh);
    }



    template <int dim>
    void
    ElectricField<dim>::add_data_vectors(DataOut<dim, dim> &data_out) const
    {
      AssertThrow(solved, ExcMessage("ElectricField::solve() has not run"));
      const std::vector<std::string> names
        = n_parts == 1 ? std::vector<std::string>{"phi"}
                       : std::vector<std::string>{"phi_re", "phi_im"};
      data_out.add_data_vector(dof_handler, solution, names);
      data_out.add_data_vector(dof_handler, solution, *postprocessor);
    }



    template <int dim>
    std::string
    ElectricField<dim>::write_output(const std::string &directory,
                                     const std::string &basename,
                                     const unsigned int counter) const
    {
      DataOut<dim> data_out;
      data_out.attach_triangulation(triangulation);
      add_data_vectors(data_out);
      data_out.build_patches(mapping, parameters.degree);
      return data_out.write_vtu_with_pvtu_record(
        directory.empty() || directory.back() == '/' ? directory
                                                     : directory + "/",
        basename,
        counter,
        triangulation.get_communicator(),
        4);
    }



    template <int dim>
    void
    ElectricField<dim>::write_output(FieldSeries       &series,
                                     const std::string &directory,
                                     const std::string &basename,
                                     const unsigned int counter,
                                     const double       time) const
    {
      if (!series.hdf5())
        {
          series.add(time, write_output(directory, basename, counter));
          return;
        }
      DataOut<dim> data_out;
      data_out.attach_triangulation(triangulation);
      add_data_vectors(data_out);
      data_out.build_patches(mapping, parameters.degree);
      series.write_hdf5(data_out,
                        basename + "_" + Utilities::int_to_string(counter, 4),
                        time);
    }



    template <int dim>
    const ElectricFieldParameters &
    ElectricField<dim>::get_parameters() const
    {
      return parameters;
    }



    template <int dim>
    const DoFHandler<dim> &
    ElectricField<dim>::get_dof_handler() const
    {
      return dof_handler;
    }



    template <int dim>
    const TrilinosWrappers::MPI::Vector &
    ElectricField<dim>::get_potential() const
    {
      return solution;
    }



    template <int dim>
    unsigned int
    ElectricField<dim>::last_iterations() const
    {
      return iterations;
    }



    template <int dim>
    types::global_dof_index
    ElectricField<dim>::n_dofs() const
    {
      return dof_handler.n_dofs();
    }



    template class ElectricField<2>;
    template class ElectricField<3>;
  } // namespace physics
} // namespace ifem
