#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/base/statistics.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Amesos.h>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      /** Thrown inside assembly (on all ranks) when J <= 0 somewhere. */
      struct InvertedElement
      {
        std::string where;
      };

      std::string
      trim(const std::string &s)
      {
        const auto b = s.find_first_not_of(" \t\n");
        const auto e = s.find_last_not_of(" \t\n");
        return b == std::string::npos ? "" : s.substr(b, e - b + 1);
      }

      // The FE and quadrature are members built in the initializer list, so
      // the degree is read before the rest of the parameters.
      unsigned int
      read_degree(ParameterHandler &prm)
      {
        prm.enter_subsection("Solid");
        const unsigned int d = prm.get_integer("Finite element degree");
        prm.leave_subsection();
        return d;
      }

      // deal.II's exceptions carry their message in print_info(); what()
      // adds a stack trace the user does not need.
      std::string
      short_message(const std::exception &e)
      {
        if (const auto *d = dynamic_cast<const ExceptionBase *>(&e))
          {
            std::ostringstream os;
            d->print_info(os);
            return trim(os.str());
          }
        return e.what();
      }

      template <int dim>
      Tensor<2, dim>
      deformation_gradient(const Tensor<2, dim> &grad_u)
      {
        Tensor<2, dim> F = grad_u;
        for (unsigned int d = 0; d < dim; ++d)
          F[d][d] += 1.;
        return F;
      }
    } // namespace

    template <int dim>
    void
    Solid<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      MeshParameters::declare_parameters(prm,
                                         "subdivided_hyper_rectangle",
                                         "8, 1 : 0, 0 : 1, 0.125 : true",
                                         0);
      prm.leave_subsection();
      OutputParameters::declare_parameters(prm, "output-solid");

      prm.enter_subsection("Solid");
      MaterialParameters::declare_parameters(prm);
      prm.declare_entry("Finite element degree",
                        "1",
                        Patterns::Integer(1, 4),
                        "Degree of the FE_Q displacement (1: Q1, 2: Q2).");
      prm.declare_entry("Density",
                        "1",
                        Patterns::Double(0.),
                        "rho_s in the reference configuration.");
      prm.declare_entry("Gravity",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "The body force per unit mass g(x, t), dim "
                        "';'-separated expressions of x, y, (z,) t (the "
                        "first dim are used if 3 are given in 2d).");
      prm.declare_entry(
        "Dirichlet boundaries",
        "",
        Patterns::Anything(),
        "'|'-separated items 'id : expr; expr[; expr] [: mask]': the "
        "displacement on boundary id, as functions of x, y, (z,) t; the "
        "optional mask (e.g. 'x', 'xy', 'z') names the constrained "
        "components, default all.");
      prm.declare_entry("Traction boundaries",
                        "",
                        Patterns::Anything(),
                        "'|'-separated items 'id : expr; expr[; expr]': a "
                        "dead load per unit reference area.");
      prm.declare_entry("Pressure boundaries",
                        "",
                        Patterns::Anything(),
                        "'|'-separated items 'id : expr': a follower "
                        "pressure p on the deformed surface (t = -p n da).");
      prm.declare_entry("Mesh transformation",
                        "",
                        Patterns::Anything(),
                        "Optional: dim ';'-separated expressions of x, y, (z) "
                        "that map the generated mesh's points (e.g. a "
                        "rectangle onto Cook's tapered membrane); boundary "
                        "ids are kept.");
      prm.declare_entry("Initial displacement",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "u at t = 0 (dynamics).");
      prm.declare_entry("Initial velocity",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "v at t = 0 (dynamics).");
      prm.declare_entry("Monitor points",
                        "",
                        Patterns::Anything(),
                        "';'-separated 'name : x, y[, z]' reference points; "
                        "each gives statistics.csv columns name_ux, name_uy "
                        "(, name_uz).");

      prm.enter_subsection("Time integration");
      prm.declare_entry("Scheme",
                        "static",
                        Patterns::Selection("static|newmark|generalized-alpha"),
                        "static: load steps with Newton; newmark: dynamics "
                        "with the Newmark rule (Beta, Gamma; 1/4, 1/2 is the "
                        "energy-conserving average acceleration); "
                        "generalized-alpha: Chung-Hulbert with the given "
                        "Spectral radius (1: no numerical dissipation).");
      prm.declare_entry("Spectral radius",
                        "1",
                        Patterns::Double(0., 1.),
                        "rho_infinity of generalized-alpha: alpha_m = (2 rho "
                        "- 1) / (rho + 1), alpha_f = rho / (rho + 1), and the "
                        "second-order Beta, Gamma (those entries are unused).");
      prm.declare_entry("Load steps",
                        "1",
                        Patterns::Integer(1),
                        "static: the loads (and Dirichlet values) grow as "
                        "k/n times their value at t = 1, k = 1..n.");
      prm.declare_entry("Max step halvings",
                        "6",
                        Patterns::Integer(0, 30),
                        "A failed load step is halved at most this often.");
      prm.declare_entry("Time step", "0.01", Patterns::Double(0.), "newmark");
      prm.declare_entry("End time", "1", Patterns::Double(0.), "newmark");
      prm.declare_entry("Beta", "0.25", Patterns::Double(0., 0.5), "Newmark");
      prm.declare_entry("Gamma", "0.5", Patterns::Double(0., 1.), "Newmark");
      prm.leave_subsection();

      prm.enter_subsection("Solver");
      prm.declare_entry("Max Newton iterations",
                        "20",
                        Patterns::Integer(1),
                        "Per load or time step.");
      prm.declare_entry("Newton relative tolerance",
                        "1e-9",
                        Patterns::Double(0.),
                        "|R| <= tol |R_0| (R_0: the first residual of the "
                        "step) ends the iteration.");
      prm.declare_entry("Newton absolute tolerance",
                        "1e-12",
                        Patterns::Double(0.),
                        "|R| <= tol ends the iteration.");
      prm.declare_entry("Linear solver",
                        "direct",
                        Patterns::Selection("direct|cg|gmres"),
                        "direct: Trilinos Amesos (small problems); cg "
                        "(symmetric, no follower pressure) or gmres with "
                        "an ML AMG preconditioner (large problems).");
      prm.declare_entry("Direct solver type",
                        "Amesos_Klu",
                        Patterns::Selection(
                          "Amesos_Klu|Amesos_Mumps|Amesos_Umfpack|"
                          "Amesos_Superludist|Amesos_Lapack"),
                        "The Amesos solver of 'direct'.");
      prm.declare_entry("Linear tolerance",
                        "1e-10",
                        Patterns::Double(0.),
                        "Relative residual of the iterative solvers.");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    template <int dim>
    void
    Solid<dim>::parse_boundary_list(const std::string             &text,
                                    const std::string             &entry,
                                    const unsigned int             n_comp,
                                    std::vector<BoundaryFunction> &list)
    {
      for (const auto &item : Utilities::split_string_list(text, '|'))
        {
          if (trim(item).empty())
            continue;
          const auto parts = Utilities::split_string_list(item, ':');
          if (parts.size() < 2 || parts.size() > 3)
            throw InputError(entry + ": cannot read '" + item
                             + "' (expected 'id : expressions [: mask]')");
          BoundaryFunction bf;
          try
            {
              bf.id = Utilities::string_to_int(parts[0]);
            }
          catch (...)
            {
              throw InputError(entry + ": '" + parts[0]
                               + "' is not a boundary id");
            }
          bf.function = make_function<dim>(parts[1], n_comp, entry);
          std::vector<bool> mask(dim, parts.size() == 2);
          if (parts.size() == 3)
            {
              if (n_comp != dim)
                throw InputError(entry + ": a mask is not allowed in '" + item
                                 + "'");
              for (const char c : parts[2])
                {
                  const int d = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
                  if (d < 0 || d >= dim)
                    throw InputError(entry + ": mask '" + parts[2]
                                     + "' may only contain x, y"
                                     + (dim == 3 ? ", z" : ""));
                  mask[d] = true;
                }
            }
          bf.mask = ComponentMask(mask);
          list.push_back(std::move(bf));
        }
    }

    template <int dim>
    Solid<dim>::Solid(ParameterHandler &prm, const MPI_Comm comm)
        : comm(comm)
        , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
        , prm(prm)
        , triangulation(comm,
                        Triangulation<dim>::none,
                        false,
                        parallel::shared::Triangulation<dim>::partition_zorder)
        , fe(FE_Q<dim>(read_degree(prm)), dim)
        , quadrature_formula(read_degree(prm) + 1)
        , face_quadrature_formula(read_degree(prm) + 1)
        , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    {
      wall_start = MPI_Wtime();
      prm.enter_subsection("Mesh");
      mesh_parameters.parse_parameters(prm);
      prm.leave_subsection();
      output_parameters.parse_parameters(prm);

      prm.enter_subsection("Solid");
      material_parameters.parse_parameters(prm, "Solid");
      material = create_material<dim>(material_parameters);
      degree   = prm.get_integer("Finite element degree");
      rho      = prm.get_double("Density");

      auto vector_function = [&](const std::string &entry) {
        std::string text  = prm.get(entry);
        auto        parts = Utilities::split_string_list(text, ';');
        if (parts.size() == 3 && dim == 2)
          text = parts[0] + ";" + parts[1];
        return make_function<dim>(text, dim, "Solid/" + entry);
      };
      gravity              = vector_function("Gravity");
      initial_displacement = vector_function("Initial displacement");
      initial_velocity     = vector_function("Initial velocity");
      if (!trim(prm.get("Mesh transformation")).empty())
        mesh_transformation = make_function<dim>(prm.get("Mesh transformation"),
                                                 dim,
                                                 "Solid/Mesh transformation");
      parse_boundary_list(prm.get("Dirichlet boundaries"),
                          "Solid/Dirichlet boundaries",
                          dim,
                          dirichlet);
      parse_boundary_list(prm.get("Traction boundaries"),
                          "Solid/Traction boundaries",
                          dim,
                          traction);
      parse_boundary_list(prm.get("Pressure boundaries"),
                          "Solid/Pressure boundaries",
                          1,
                          pressure);
      for (const auto &item :
           Utilities::split_string_list(prm.get("Monitor points"), ';'))
        {
          const auto          parts = Utilities::split_string_list(item, ':');
          std::vector<double> x;
          try
            {
              if (parts.size() != 2)
                throw std::invalid_argument("");
              x = Utilities::string_to_double(
                Utilities::split_string_list(parts[1], ','));
            }
          catch (...)
            {
              throw InputError("Solid/Monitor points: cannot read '" + item
                               + "' (expected 'name : x, y[, z]')");
            }
          if (x.size() != dim)
            throw InputError("Solid/Monitor points: '" + item + "' needs "
                             + std::to_string(dim) + " coordinates");
          Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = x[d];
          monitors.emplace_back(parts[0], p);
        }

      prm.enter_subsection("Time integration");
      scheme        = prm.get("Scheme");
      n_load_steps  = prm.get_integer("Load steps");
      max_halvings  = prm.get_integer("Max step halvings");
      dt            = prm.get_double("Time step");
      end_time      = prm.get_double("End time");
      newmark_beta  = prm.get_double("Beta");
      newmark_gamma = prm.get_double("Gamma");
      if (scheme == "generalized-alpha")
        {
          const double r = prm.get_double("Spectral radius");
          alpha_m        = (2. * r - 1.) / (r + 1.);
          alpha_f        = r / (r + 1.);
          newmark_gamma  = 0.5 - alpha_m + alpha_f;
          newmark_beta
            = 0.25 * (1. - alpha_m + alpha_f) * (1. - alpha_m + alpha_f);
        }
      prm.leave_subsection();
      if (scheme != "static" && !(dt > 0))
        throw InputError("Solid/Time integration/Time step must be positive");
      if (scheme == "newmark" && !(newmark_beta > 0))
        throw InputError("Solid/Time integration/Beta must be positive (an "
                         "implicit Newmark scheme)");

      prm.enter_subsection("Solver");
      max_newton         = prm.get_integer("Max Newton iterations");
      newton_rel_tol     = prm.get_double("Newton relative tolerance");
      newton_abs_tol     = prm.get_double("Newton absolute tolerance");
      linear_solver      = prm.get("Linear solver");
      direct_solver_type = prm.get("Direct solver type");
      if (!Amesos().Query(direct_solver_type))
        throw InputError("Solid/Solver/Direct solver type = "
                         + direct_solver_type
                         + ": this Trilinos has no such Amesos solver "
                           "(Amesos_Klu is always there)");
      linear_tol = prm.get_double("Linear tolerance");
      prm.leave_subsection();
      prm.leave_subsection();

      if (linear_solver == "cg" && !pressure.empty())
        throw InputError("Solid/Solver/Linear solver = cg needs a symmetric "
                         "tangent; a follower pressure makes it "
                         "non-symmetric: use gmres or direct");

      create_mesh(triangulation, mesh_parameters);
      if (mesh_transformation)
        GridTools::transform(
          [this](const Point<dim> &p) {
            Point<dim> q;
            for (unsigned int d = 0; d < dim; ++d)
              q[d] = mesh_transformation->value(p, d);
            return q;
          },
          triangulation);
      setup_system();

      // Monitor points must lie in the reference mesh.
      for (const auto &m : monitors)
        {
          // deal.II throws, or returns an invalid iterator, for a point
          // outside the mesh
          bool found = false;
          try
            {
              const auto cp = GridTools::find_active_cell_around_point(
                StaticMappingQ1<dim>::mapping,
                dof_handler,
                m.second);
              found
                = cp.first.state() == IteratorState::valid
                  && GeometryInfo<dim>::is_inside_unit_cell(cp.second, 1e-8);
            }
          catch (...)
            {}
          if (!found)
            throw InputError("Solid/Monitor points: '" + m.first + "' at "
                             + point_string(m.second)
                             + " is outside the solid mesh");
        }
    }

    template <int dim>
    Solid<dim>::~Solid() = default;

    template <int dim>
    void
    Solid<dim>::setup_system()
    {
      dof_handler.reinit(triangulation);
      dof_handler.distribute_dofs(fe);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler,
                                              locally_relevant_dofs);

      hanging_node_constraints.clear();
      DoFTools::make_hanging_node_constraints(dof_handler,
                                              hanging_node_constraints);
      hanging_node_constraints.close();

      newton_constraints.clear();
      DoFTools::make_hanging_node_constraints(dof_handler, newton_constraints);
      for (const auto &d : dirichlet)
        VectorTools::interpolate_boundary_values(dof_handler,
                                                 d.id,
                                                 Functions::ZeroFunction<dim>(
                                                   dim),
                                                 newton_constraints,
                                                 d.mask);
      newton_constraints.close();

      DynamicSparsityPattern dsp(locally_relevant_dofs);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      dsp,
                                      newton_constraints,
                                      false);
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 locally_owned_dofs,
                                                 comm,
                                                 locally_relevant_dofs);
      system_matrix.reinit(locally_owned_dofs, locally_owned_dofs, dsp, comm);
      system_rhs.reinit(locally_owned_dofs, comm);

      const unsigned int n = dof_handler.n_dofs();
      for (auto *vec : {&u, &v, &a, &u_old, &v_old, &a_old, &v_fsi_previous})
        vec->reinit(n);

      const ComponentMask all(dim, true);
      DoFTools::extract_constant_modes(dof_handler, all, constant_modes);

      // The nodes: support points, with the DoF of each component. Every
      // rank knows every cell (parallel::shared, no artificial cells).
      std::vector<int>                                      node_of_dof(n, -1);
      std::vector<Point<dim>>                               point_of_dof(n);
      std::vector<std::array<types::global_dof_index, dim>> dofs_of_x(n);
      FEValues<dim>                                         fe_values(fe,
                              Quadrature<dim>(fe.get_unit_support_points()),
                              update_quadrature_points);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(cell_dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            if (fe.system_to_component_index(i).first == 0)
              {
                const unsigned int base
                  = fe.system_to_component_index(i).second;
                const auto g    = cell_dofs[i];
                point_of_dof[g] = fe_values.quadrature_point(i);
                for (unsigned int j = 0; j < fe.n_dofs_per_cell(); ++j)
                  if (fe.system_to_component_index(j).second == base)
                    dofs_of_x[g][fe.system_to_component_index(j).first]
                      = cell_dofs[j];
                node_of_dof[g] = 1;
              }
        }
      node_points.clear();
      node_dofs.clear();
      for (unsigned int g = 0; g < n; ++g)
        if (node_of_dof[g] == 1)
          {
            node_points.push_back(point_of_dof[g]);
            node_dofs.push_back(dofs_of_x[g]);
          }

      pcout << "solid: " << triangulation.n_active_cells() << " cells, "
            << dof_handler.n_dofs() << " DoFs (Q" << degree << ", "
            << material->name() << ", " << dim << "d)" << std::endl;
    }

    template <int dim>
    double
    Solid<dim>::assemble(const bool            matrix,
                         const double          load,
                         const double          time,
                         const double          mass_coefficient,
                         const Vector<double> *acceleration,
                         const bool            stiffness)
    {
      TimerOutput::Scope scope(timer, "assembly");
      if (matrix)
        system_matrix = 0;
      system_rhs = 0;

      const UpdateFlags flags = update_values | update_gradients
                                | update_quadrature_points | update_JxW_values;
      FEValues<dim>                    fe_values(fe, quadrature_formula, flags);
      FEFaceValues<dim>                fe_face(fe,
                                face_quadrature_formula,
                                flags | update_normal_vectors);
      const FEValuesExtractors::Vector disp(0);
      const unsigned int               n_dofs = fe.n_dofs_per_cell();
      const unsigned int               n_q    = quadrature_formula.size();
      FullMatrix<double>               cell_matrix(n_dofs, n_dofs);
      Vector<double>                   cell_rhs(n_dofs);
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<Tensor<2, dim>>          grad_u(n_q);
      std::vector<Tensor<1, dim>>          acc(n_q);
      std::vector<Tensor<2, dim>>          Grad(n_dofs);
      std::vector<Tensor<1, dim>>          N(n_dofs);
      std::vector<SymmetricTensor<2, dim>> FtG(n_dofs), CFtG(n_dofs);
      Vector<double>                       g_value(dim), t_value(dim);
      std::string                          inverted;
      std::vector<unsigned int>            component(n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        component[i] = fe.system_to_component_index(i).first;

      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          cell_matrix = 0;
          cell_rhs    = 0;
          fe_values[disp].get_function_gradients(u, grad_u);
          if (acceleration)
            fe_values[disp].get_function_values(*acceleration, acc);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const Tensor<2, dim> F = deformation_gradient(grad_u[q]);
              const double         J = determinant(F);
              if (!(J > 0))
                {
                  if (inverted.empty())
                    inverted = "cell " + cell->id().to_string() + " at "
                               + point_string(cell->center())
                               + " (J = " + std::to_string(J) + ")";
                  continue;
                }
              const SymmetricTensor<2, dim> C = symmetrize(transpose(F) * F);
              const auto           st         = material->stress_and_tangent(C);
              const Tensor<2, dim> S          = st.S;
              const Tensor<2, dim> P          = F * S;
              const double         JxW        = fe_values.JxW(q);
              gravity->set_time(time);
              gravity->vector_value(fe_values.quadrature_point(q), g_value);
              Tensor<1, dim> body;
              for (unsigned int d = 0; d < dim; ++d)
                body[d] = load * rho * g_value[d];
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  Grad[i]  = fe_values[disp].gradient(i, q);
                  N[i]     = fe_values[disp].value(i, q);
                  FtG[i]   = symmetrize(transpose(F) * Grad[i]);
                  CFtG[i]  = st.tangent * FtG[i];
                  double r = scalar_product(P, Grad[i]) - body * N[i];
                  if (acceleration)
                    r += rho * (acc[q] * N[i]);
                  cell_rhs(i) -= r * JxW;
                }
              // The volume tangent is symmetric: fill the lower half. A shape
              // function of the FESystem has one nonzero component, so the
              // geometric and mass terms only couple equal components.
              if (matrix)
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    const unsigned int   ci      = component[i];
                    const Tensor<1, dim> SgradNi = S * Grad[i][ci];
                    for (unsigned int j = 0; j <= i; ++j)
                      {
                        double k = 0;
                        if (stiffness)
                          k += CFtG[i] * FtG[j];
                        if (component[j] == ci)
                          {
                            if (stiffness)
                              k += SgradNi * Grad[j][ci];
                            k += mass_coefficient * rho * N[i][ci] * N[j][ci];
                          }
                        cell_matrix(i, j) += k * JxW;
                      }
                  }
            }

          if (matrix)
            for (unsigned int i = 0; i < n_dofs; ++i)
              for (unsigned int j = i + 1; j < n_dofs; ++j)
                cell_matrix(i, j) = cell_matrix(j, i);

          if (cell->at_boundary() && (!traction.empty() || !pressure.empty()))
            for (const auto f : cell->face_indices())
              {
                if (!cell->face(f)->at_boundary())
                  continue;
                const auto id = cell->face(f)->boundary_id();
                for (const auto &t : traction)
                  if (t.id == id)
                    {
                      fe_face.reinit(cell, f);
                      t.function->set_time(time);
                      for (unsigned int q = 0; q < fe_face.n_quadrature_points;
                           ++q)
                        {
                          t.function->vector_value(fe_face.quadrature_point(q),
                                                   t_value);
                          Tensor<1, dim> tt;
                          for (unsigned int d = 0; d < dim; ++d)
                            tt[d] = load * t_value[d];
                          for (unsigned int i = 0; i < n_dofs; ++i)
                            cell_rhs(i) += tt * fe_face[disp].value(i, q)
                                           * fe_face.JxW(q);
                        }
                    }
                for (const auto &p : pressure)
                  if (p.id == id)
                    {
                      fe_face.reinit(cell, f);
                      p.function->set_time(time);
                      std::vector<Tensor<2, dim>> grad_uf(
                        fe_face.n_quadrature_points);
                      fe_face[disp].get_function_gradients(u, grad_uf);
                      for (unsigned int q = 0; q < fe_face.n_quadrature_points;
                           ++q)
                        {
                          const double pv
                            = load
                              * p.function->value(fe_face.quadrature_point(q));
                          const Tensor<2, dim> F
                            = deformation_gradient(grad_uf[q]);
                          const double J = determinant(F);
                          if (!(J > 0))
                            continue; // reported by the cell loop
                          const Tensor<2, dim> FinvT = transpose(invert(F));
                          const Tensor<1, dim> N0    = fe_face.normal_vector(q);
                          // t da = -p J F^-T N dA (Nanson)
                          const Tensor<1, dim> cofN = J * FinvT * N0;
                          for (unsigned int i = 0; i < n_dofs; ++i)
                            {
                              const Tensor<1, dim> Ni
                                = fe_face[disp].value(i, q);
                              cell_rhs(i) -= pv * (Ni * cofN) * fe_face.JxW(q);
                              if (matrix && stiffness)
                                for (unsigned int j = 0; j < n_dofs; ++j)
                                  {
                                    const Tensor<2, dim> dF
                                      = fe_face[disp].gradient(j, q);
                                    // d(J F^-T)[dF] = J ((F^-T : dF) F^-T -
                                    // F^-T dF^T F^-T)
                                    const Tensor<2, dim> dcof
                                      = J
                                        * (scalar_product(FinvT, dF) * FinvT
                                           - FinvT * transpose(dF) * FinvT);
                                    // R = f_int - f_ext, f_ext = -p cof N
                                    cell_matrix(i, j) += pv * (Ni * (dcof * N0))
                                                         * fe_face.JxW(q);
                                  }
                            }
                        }
                    }
              }

          if (matrix)
            newton_constraints.distribute_local_to_global(cell_matrix,
                                                          cell_rhs,
                                                          dofs,
                                                          system_matrix,
                                                          system_rhs);
          else
            newton_constraints.distribute_local_to_global(cell_rhs,
                                                          dofs,
                                                          system_rhs);
        }
      if (matrix)
        system_matrix.compress(VectorOperation::add);
      system_rhs.compress(VectorOperation::add);

      // J <= 0 on one rank: every rank must leave together.
      const auto all = Utilities::MPI::all_gather(comm, inverted);
      for (const auto &s : all)
        if (!s.empty())
          throw InvertedElement{s};
      return system_rhs.l2_norm();
    }

    template <int dim>
    unsigned int
    Solid<dim>::solve_linear(Vector<double> &du)
    {
      TimerOutput::Scope            scope(timer, "linear solver");
      TrilinosWrappers::MPI::Vector x(locally_owned_dofs, comm);
      unsigned int                  its = 0;
      if (linear_solver == "direct")
        {
          SolverControl                  control(1, 0);
          TrilinosWrappers::SolverDirect solver(
            control,
            TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                           direct_solver_type));
          solver.solve(system_matrix, x, system_rhs);
          its = 1;
        }
      else
        {
          TrilinosWrappers::PreconditionAMG                 amg;
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = true;
          data.higher_order_elements = degree > 1;
          data.constant_modes        = constant_modes;
          data.smoother_sweeps       = 2;
          data.aggregation_threshold = 0.02;
          amg.initialize(system_matrix, data);
          SolverControl control(5000,
                                std::max(linear_tol * system_rhs.l2_norm(),
                                         1e-300));
          try
            {
              if (linear_solver == "cg")
                {
                  TrilinosWrappers::SolverCG solver(control);
                  solver.solve(system_matrix, x, system_rhs, amg);
                }
              else
                {
                  TrilinosWrappers::SolverGMRES solver(
                    control,
                    TrilinosWrappers::SolverGMRES::AdditionalData(false, 200));
                  solver.solve(system_matrix, x, system_rhs, amg);
                }
            }
          catch (const std::exception &e)
            {
              throw SolverFailure("solid: the linear solver (" + linear_solver
                                  + " + AMG) failed after "
                                  + std::to_string(control.last_step())
                                  + " iterations (" + short_message(e)
                                  + "); try Solid/Solver/Linear solver = "
                                    "direct");
            }
          its = control.last_step();
        }
      du = Vector<double>(x); // gathers the complete vector on every rank
      newton_constraints.distribute(du);
      return its;
    }

    template <int dim>
    void
    Solid<dim>::apply_dirichlet(const double load, const double time)
    {
      for (const auto &d : dirichlet)
        {
          d.function->set_time(time);
          std::map<types::global_dof_index, double> values;
          VectorTools::interpolate_boundary_values(dof_handler,
                                                   d.id,
                                                   *d.function,
                                                   values,
                                                   d.mask);
          for (const auto &[dof, value] : values)
            u[dof] = load * value;
        }
      hanging_node_constraints.distribute(u);
    }

    template <int dim>
    bool
    Solid<dim>::newton(const double load,
                       const double time,
                       const bool   newmark,
                       const double dt_step,
                       std::string &why)
    {
      last_newton_iterations = 0;
      last_linear_iterations = 0;
      const double c_mass
        = newmark ? 1. / (newmark_beta * dt_step * dt_step) : 0.;
      // generalized-alpha: the balance at u_{n+1-af}, a_{n+1-am}, t_{n+1-af};
      // the tangent with respect to u_{n+1} is (1 - af) times the one
      // assembled at u_{n+1-af} with the mass scaled by (1 - am) / (1 - af).
      const double   am = newmark ? alpha_m : 0., af = newmark ? alpha_f : 0.;
      Vector<double> u_new, a_alpha;
      double         res0 = -1;
      Vector<double> du(u.size());
      std::ostringstream history;
      history << std::setprecision(2);
      for (unsigned int it = 0; it <= max_newton; ++it)
        {
          if (newmark)
            {
              // a_{n+1} from the Newmark displacement update
              for (unsigned int i = 0; i < u.size(); ++i)
                a[i] = c_mass * (u[i] - u_old[i] - dt_step * v_old[i])
                       - (1. / (2. * newmark_beta) - 1.) * a_old[i];
            }
          double res;
          if (newmark)
            {
              a_alpha = a;
              a_alpha.sadd(1. - am, am, a_old);
              u_new = u;
              u.sadd(1. - af, af, u_old);
            }
          try
            {
              res = assemble(true,
                             load,
                             time - af * dt_step,
                             c_mass * (1. - am) / (1. - af),
                             newmark ? &a_alpha : nullptr);
            }
          catch (const InvertedElement &e)
            {
              if (newmark)
                u = u_new;
              why = "inverted element in " + e.where;
              return false;
            }
          if (newmark)
            u = u_new;
          if (res0 < 0)
            res0 = res;
          if (!std::isfinite(res))
            {
              why = "the residual is not finite";
              return false;
            }
          if (res <= newton_abs_tol || (it > 0 && res <= newton_rel_tol * res0))
            {
              last_newton_iterations = it;
              return true;
            }
          history << " " << res;
          if (it == max_newton)
            break;
          last_linear_iterations += solve_linear(du);
          u.add(1. / (1. - af), du);
          // Near round-off the residual stalls at a floor set by the
          // stiffness; an update that is negligible against u is converged.
          if (it > 0 && du.l2_norm() <= newton_rel_tol * u.l2_norm())
            {
              last_newton_iterations = it + 1;
              return true;
            }
        }
      std::ostringstream os;
      os << "Newton did not converge in " << max_newton
         << " iterations (residuals" << history.str() << ")";
      why = os.str();
      return false;
    }

    template <int dim>
    void
    Solid<dim>::solve_static()
    {
      Timer        timer;
      double       lambda = 0., dlambda = 1. / n_load_steps;
      unsigned int halvings = 0, step = 0;
      while (lambda < 1. - 1e-12)
        {
          const double target = std::min(1., lambda + dlambda);
          u_old               = u;
          apply_dirichlet(target, 1.);
          std::string why;
          if (newton(target, 1., false, 0., why))
            {
              lambda = target;
              ++step;
              pcout << "  load step " << step << ": load factor " << lambda
                    << ", " << last_newton_iterations << " Newton, "
                    << last_linear_iterations << " linear iterations"
                    << std::endl;
              if (statistics)
                {
                  record_statistics(step, lambda);
                  if (output_parameters.write_fields
                      && ((output_parameters.interval > 0
                           && step % output_parameters.interval == 0)
                          || lambda >= 1. - 1e-12))
                    write_output(step, lambda);
                }
              continue;
            }
          u = u_old;
          if (halvings >= max_halvings)
            {
              if (statistics && output_parameters.write_fields)
                write_output(step, lambda);
              throw SolverFailure(
                "solid: load step " + std::to_string(step + 1)
                + " (load factor " + std::to_string(lambda) + " -> "
                + std::to_string(target) + ") failed after "
                + std::to_string(halvings) + " step halvings: " + why
                + ". The last converged state (load factor "
                + std::to_string(lambda)
                + ") is written; try more Solid/Time integration/Load steps");
            }
          ++halvings;
          dlambda *= 0.5;
          pcout << "  load step " << step + 1 << " failed (" << why
                << "); halving the load increment to " << dlambda << std::endl;
        }
    }

    template <int dim>
    void
    Solid<dim>::initialize_dynamics()
    {
      current_time = 0;
      // interpolate() fills the DoFs of locally owned cells only: do it on
      // the distributed vector and gather.
      TrilinosWrappers::MPI::Vector tmp(locally_owned_dofs, comm);
      VectorTools::interpolate(dof_handler, *initial_displacement, tmp);
      u = Vector<double>(tmp);
      VectorTools::interpolate(dof_handler, *initial_velocity, tmp);
      v = Vector<double>(tmp);
      apply_dirichlet(1., 0.);
      hanging_node_constraints.distribute(v);
      for (const auto &line : newton_constraints.get_lines())
        if (line.entries.empty())
          v[line.index] = 0; // fixed Dirichlet DoFs do not move
      // M a0 = f_ext - f_int(u0)
      try
        {
          assemble(true, 1., 0., 1., nullptr, false);
        }
      catch (const InvertedElement &e)
        {
          throw InputError("Solid/Initial displacement inverts an element: "
                           + e.where);
        }
      solve_linear(a);
    }

    template <int dim>
    void
    Solid<dim>::do_time_step(const double dt_step)
    {
      u_old          = u;
      v_old          = v;
      a_old          = a;
      const double t = current_time + dt_step;
      // predictor: constant velocity, Dirichlet values at t
      u.add(dt_step, v_old);
      apply_dirichlet(1., t);
      std::string why;
      if (!newton(1., t, true, dt_step, why))
        {
          u = u_old;
          v = v_old;
          a = a_old;
          throw SolverFailure("solid: time step at t = " + std::to_string(t)
                              + " failed: " + why
                              + "; try a smaller Solid/Time integration/Time "
                                "step");
        }
      // the Newmark velocity with the converged a
      for (unsigned int i = 0; i < u.size(); ++i)
        v[i] = v_old[i]
               + dt_step
                   * ((1. - newmark_gamma) * a_old[i] + newmark_gamma * a[i]);
      current_time = t;
    }

    template <int dim>
    void
    Solid<dim>::record_statistics(const unsigned int step, const double time)
    {
      statistics->add_value("time", time);
      statistics->add_value("step", step);
      statistics->add_value("newton_iterations", last_newton_iterations);
      statistics->add_value("linear_iterations", last_linear_iterations);
      statistics->add_value("wall_time", MPI_Wtime() - wall_start);
      const char *names[3] = {"_ux", "_uy", "_uz"};
      for (const auto &m : monitors)
        {
          const Tensor<1, dim> d = point_displacement(m.second);
          for (unsigned int c = 0; c < dim; ++c)
            statistics->add_value(m.first + names[c], d[c]);
        }
      if (scheme != "static")
        {
          const double k = kinetic_energy(), w = strain_energy();
          statistics->add_value("kinetic_energy", k);
          statistics->add_value("strain_energy", w);
          statistics->add_value("total_energy", k + w);
        }
      statistics->end_row();
    }

    template <int dim>
    void
    Solid<dim>::run()
    {
      output_parameters.create_directory();
      write_parameters(prm, output_parameters.file("parameters.prm"));
      statistics = std::make_unique<Statistics>(comm,
                                                output_parameters.file(
                                                  "statistics.csv"));
      pvd = std::make_unique<PVDRecord>(output_parameters.file("solid.pvd"));
      if (output_parameters.write_fields)
        write_output(0, 0.);

      if (scheme == "static")
        {
          // the unloaded state is row 0 (and the last good state if the
          // first load step fails)
          last_newton_iterations = last_linear_iterations = 0;
          record_statistics(0, 0.);
          solve_static();
        }
      else
        {
          initialize_dynamics();
          last_newton_iterations = last_linear_iterations = 0;
          record_statistics(0, 0.);
          const unsigned int n_steps
            = static_cast<unsigned int>(std::ceil(end_time / dt - 1e-8));
          for (unsigned int step = 1; step <= n_steps; ++step)
            {
              try
                {
                  do_time_step(std::min(dt, end_time - current_time));
                }
              catch (const SolverFailure &)
                {
                  if (output_parameters.write_fields)
                    write_output(step - 1, current_time);
                  throw;
                }
              record_statistics(step, current_time);
              if (output_parameters.write_fields
                  && ((output_parameters.interval > 0
                       && step % output_parameters.interval == 0)
                      || (output_parameters.interval == 0 && step == n_steps)))
                write_output(step, current_time);
            }
        }
      std::ostringstream os;
      for (const auto &m : monitors)
        {
          const Tensor<1, dim> d = point_displacement(m.second);
          os << "  " << m.first << ": u = " << std::setprecision(8) << d
             << "\n";
        }
      pcout << "solid: done in " << MPI_Wtime() - wall_start << " s\n"
            << os.str() << std::flush;
      timer.print_summary();
    }

    template <int dim>
    Tensor<1, dim>
    Solid<dim>::point_displacement(const Point<dim> &p) const
    {
      const auto cp = GridTools::find_active_cell_around_point(
        StaticMappingQ1<dim>::mapping,
        dof_handler,
        p);
      const Quadrature<dim> q(
        GeometryInfo<dim>::project_to_unit_cell(cp.second));
      FEValues<dim> fv(fe, q, update_values);
      fv.reinit(cp.first);
      std::vector<Tensor<1, dim>> val(1);
      fv[FEValuesExtractors::Vector(0)].get_function_values(u, val);
      return val[0];
    }

    template <int dim>
    double
    Solid<dim>::strain_energy() const
    {
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>> grad_u(quadrature_formula.size());
      double                      w = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_gradients(u, grad_u);
            for (unsigned int q = 0; q < grad_u.size(); ++q)
              {
                const Tensor<2, dim> F = deformation_gradient(grad_u[q]);
                w += material->energy(symmetrize(transpose(F) * F)) * fv.JxW(q);
              }
          }
      return Utilities::MPI::sum(w, comm);
    }

    template <int dim>
    double
    Solid<dim>::kinetic_energy() const
    {
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_values | update_JxW_values);
      std::vector<Tensor<1, dim>> vel(quadrature_formula.size());
      double                      k = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_values(v, vel);
            for (unsigned int q = 0; q < vel.size(); ++q)
              k += 0.5 * rho * (vel[q] * vel[q]) * fv.JxW(q);
          }
      return Utilities::MPI::sum(k, comm);
    }

    template <int dim>
    double
    Solid<dim>::reference_volume() const
    {
      return GridTools::volume(triangulation);
    }

    template <int dim>
    std::pair<double, double>
    Solid<dim>::displacement_errors(const Function<dim> &exact) const
    {
      const QGauss<dim>           q(degree + 3);
      FEValues<dim>               fv(fe,
                       q,
                       update_values | update_gradients
                         | update_quadrature_points | update_JxW_values);
      std::vector<Tensor<1, dim>> val(q.size());
      std::vector<Tensor<2, dim>> grad(q.size());
      double                      l2 = 0, h1 = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_values(u, val);
            fv[FEValuesExtractors::Vector(0)].get_function_gradients(u, grad);
            for (unsigned int k = 0; k < q.size(); ++k)
              for (unsigned int c = 0; c < dim; ++c)
                {
                  const double e
                    = val[k][c] - exact.value(fv.quadrature_point(k), c);
                  const Tensor<1, dim> ge
                    = grad[k][c] - exact.gradient(fv.quadrature_point(k), c);
                  l2 += e * e * fv.JxW(k);
                  h1 += ge * ge * fv.JxW(k);
                }
          }
      return {std::sqrt(Utilities::MPI::sum(l2, comm)),
              std::sqrt(Utilities::MPI::sum(h1, comm))};
    }

    template <int dim>
    void
    Solid<dim>::set_gravity(std::unique_ptr<Function<dim>> g)
    {
      AssertThrow(g && g->n_components == dim,
                  ExcMessage(
                    "Solid::set_gravity needs a dim-component function"));
      gravity = std::move(g);
    }

    template <int dim>
    double
    Solid<dim>::density() const
    {
      return rho;
    }

    template <int dim>
    const DoFHandler<dim> &
    Solid<dim>::get_dof_handler() const
    {
      return dof_handler;
    }

    template <int dim>
    const Vector<double> &
    Solid<dim>::displacement() const
    {
      return u;
    }

    template <int dim>
    void
    Solid<dim>::set_displacement(const Vector<double> &new_u)
    {
      AssertThrow(new_u.size() == u.size(),
                  ExcDimensionMismatch(new_u.size(), u.size()));
      u = new_u;
    }

    template <int dim>
    const Quadrature<dim> &
    Solid<dim>::quadrature() const
    {
      return quadrature_formula;
    }

    template <int dim>
    std::vector<types::global_dof_index>
    Solid<dim>::rank_independent_dof_order() const
    {
      const auto                           invalid = numbers::invalid_dof_index;
      std::vector<types::global_dof_index> order(dof_handler.n_dofs(), invalid);
      std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
      types::global_dof_index              next = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(cell_dofs);
          for (const auto g : cell_dofs)
            if (order[g] == invalid)
              order[g] = next++;
        }
      AssertThrow(next == order.size(),
                  ExcMessage("solid: a DoF belongs to no cell"));
      return order;
    }

    template <int dim>
    unsigned int
    Solid<dim>::n_nodes() const
    {
      return node_points.size();
    }

    template <int dim>
    const std::vector<Point<dim>> &
    Solid<dim>::reference_positions() const
    {
      return node_points;
    }

    template <int dim>
    const std::vector<std::array<types::global_dof_index, dim>> &
    Solid<dim>::node_dof_indices() const
    {
      return node_dofs;
    }

    template <int dim>
    std::vector<Point<dim>>
    Solid<dim>::current_positions() const
    {
      std::vector<Point<dim>> x(node_points);
      for (unsigned int n = 0; n < x.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          x[n][d] += u[node_dofs[n][d]];
      return x;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::nodal_velocities() const
    {
      std::vector<Tensor<1, dim>> w(node_points.size());
      for (unsigned int n = 0; n < w.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          w[n][d] = v[node_dofs[n][d]];
      return w;
    }

    template <int dim>
    std::vector<Tensor<1, dim>>
    Solid<dim>::nodal_accelerations() const
    {
      std::vector<Tensor<1, dim>> w(node_points.size());
      for (unsigned int n = 0; n < w.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          w[n][d] = a[node_dofs[n][d]];
      return w;
    }

    template <int dim>
    void
    Solid<dim>::set_nodal_velocities(const std::vector<Tensor<1, dim>> &w)
    {
      if (w.size() != node_points.size())
        throw InputError("Solid::set_nodal_velocities: "
                         + std::to_string(w.size()) + " velocities for "
                         + std::to_string(node_points.size()) + " nodes");
      for (unsigned int n = 0; n < w.size(); ++n)
        for (unsigned int d = 0; d < dim; ++d)
          v[node_dofs[n][d]] = w[n][d];
      // hanging nodes follow their masters, so the FE field stays conforming
      hanging_node_constraints.distribute(v);
    }

    template <int dim>
    void
    Solid<dim>::advance_positions(const double dt_step)
    {
      u.add(dt_step, v);
      for (unsigned int i = 0; i < v.size(); ++i)
        a[i] = (v[i] - v_fsi_previous[i]) / dt_step;
      v_fsi_previous = v;
      current_time += dt_step;
    }

    template <int dim>
    FSIForce<dim>
    Solid<dim>::fsi_force(const double                       rho_f,
                          const double                       mu_f,
                          const Tensor<1, dim>              &g,
                          const std::vector<Tensor<1, dim>> &accelerations,
                          const VelocityGradient            &grad_v,
                          const std::vector<Tensor<1, dim>> &extra) const
    {
      const unsigned int n_nodes_total = node_points.size();
      if (accelerations.size() != n_nodes_total
          || (!extra.empty() && extra.size() != n_nodes_total))
        throw InputError("Solid::fsi_force: the accelerations and extra "
                         "forces need one entry per solid node ("
                         + std::to_string(n_nodes_total) + ")");
      // nodal accelerations as a DoF vector, to evaluate a_h at q points
      Vector<double> acc(u.size());
      for (unsigned int n = 0; n < n_nodes_total; ++n)
        for (unsigned int d = 0; d < dim; ++d)
          acc[node_dofs[n][d]] = accelerations[n][d];

      const double   drho = rho - rho_f;
      Vector<double> f_inert(u.size()), f_int(u.size()), f_ext(u.size());
      FEValues<dim>  fv(fe,
                       quadrature_formula,
                       update_values | update_gradients
                         | update_quadrature_points | update_JxW_values);
      const FEValuesExtractors::Vector     disp(0);
      const unsigned int                   n_dofs = fe.n_dofs_per_cell();
      const unsigned int                   n_q    = quadrature_formula.size();
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<Tensor<2, dim>>          grad_u(n_q);
      std::vector<Tensor<1, dim>>          u_q(n_q), a_q(n_q);
      std::string                          inverted;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            cell->get_dof_indices(dofs);
            fv[disp].get_function_gradients(u, grad_u);
            fv[disp].get_function_values(u, u_q);
            fv[disp].get_function_values(acc, a_q);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Tensor<2, dim> F = deformation_gradient(grad_u[q]);
                const double         J = determinant(F);
                if (!(J > 0))
                  {
                    // all ranks must leave together: report after the loop
                    if (inverted.empty())
                      inverted
                        = "solid: inverted element (J = " + std::to_string(J)
                          + ") in cell " + cell->id().to_string() + " at "
                          + point_string(cell->center())
                          + " at t = " + std::to_string(current_time);
                    continue;
                  }
                Tensor<2, dim> P = F
                                   * Tensor<2, dim>(material->stress(
                                     symmetrize(transpose(F) * F)));
                if (grad_v)
                  {
                    const Point<dim>     x = fv.quadrature_point(q) + u_q[q];
                    const Tensor<2, dim> L
                      = grad_v(cell->active_cell_index(), q, x);
                    const Tensor<2, dim> sigma_f = mu_f * (L + transpose(L));
                    P -= J * sigma_f * transpose(invert(F));
                  }
                const double JxW = fv.JxW(q);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    const Tensor<1, dim> Ni = fv[disp].value(i, q);
                    f_inert(dofs[i]) += drho * (a_q[q] * Ni) * JxW;
                    f_int(dofs[i])
                      += scalar_product(P, fv[disp].gradient(i, q)) * JxW;
                    f_ext(dofs[i]) += drho * (g * Ni) * JxW;
                  }
              }
          }
      for (const auto &msg : Utilities::MPI::all_gather(comm, inverted))
        if (!msg.empty())
          throw SolverFailure(msg);
      Utilities::MPI::sum(f_inert, comm, f_inert);
      Utilities::MPI::sum(f_int, comm, f_int);
      Utilities::MPI::sum(f_ext, comm, f_ext);

      FSIForce<dim> r;
      for (auto *w : {&r.inertial, &r.internal, &r.external, &r.total})
        w->resize(n_nodes_total);
      for (unsigned int n = 0; n < n_nodes_total; ++n)
        for (unsigned int d = 0; d < dim; ++d)
          {
            const auto i     = node_dofs[n][d];
            r.inertial[n][d] = f_inert(i);
            r.internal[n][d] = f_int(i);
            r.external[n][d] = f_ext(i) + (extra.empty() ? 0. : extra[n][d]);
            r.total[n][d]
              = -r.inertial[n][d] - r.internal[n][d] + r.external[n][d];
          }
      return r;
    }

    template <int dim>
    double
    Solid<dim>::elastic_cell_terms(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const Vector<double>                                 &displacement,
      Vector<double>                                       &force,
      FullMatrix<double>                                   *tangent) const
    {
      FEValues<dim> fv(fe,
                       quadrature_formula,
                       update_gradients | update_JxW_values);
      fv.reinit(cell);
      const FEValuesExtractors::Vector     disp(0);
      const unsigned int                   n_dofs = fe.n_dofs_per_cell();
      const unsigned int                   n_q    = quadrature_formula.size();
      std::vector<Tensor<2, dim>>          grad_u(n_q), Grad(n_dofs);
      std::vector<SymmetricTensor<2, dim>> FtG(n_dofs), CFtG(n_dofs);
      fv[disp].get_function_gradients(displacement, grad_u);
      force.reinit(n_dofs);
      if (tangent)
        tangent->reinit(n_dofs, n_dofs);
      double jmin = std::numeric_limits<double>::max();
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const Tensor<2, dim> F = deformation_gradient(grad_u[q]);
          const double         J = determinant(F);
          jmin                   = std::min(jmin, J);
          if (!(J > 0))
            continue;
          const SymmetricTensor<2, dim> C   = symmetrize(transpose(F) * F);
          const auto                    st  = material->stress_and_tangent(C);
          const Tensor<2, dim>          S   = st.S;
          const Tensor<2, dim>          P   = F * S;
          const double                  JxW = fv.JxW(q);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              Grad[i] = fv[disp].gradient(i, q);
              force(i) += scalar_product(P, Grad[i]) * JxW;
              if (tangent)
                {
                  FtG[i]  = symmetrize(transpose(F) * Grad[i]);
                  CFtG[i] = st.tangent * FtG[i];
                }
            }
          // as in assemble(): a shape function has one nonzero component,
          // so the geometric term only couples equal components
          if (tangent)
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                const unsigned int   ci = fe.system_to_component_index(i).first;
                const Tensor<1, dim> SgradNi = S * Grad[i][ci];
                for (unsigned int j = 0; j < n_dofs; ++j)
                  {
                    double k = CFtG[i] * FtG[j];
                    if (fe.system_to_component_index(j).first == ci)
                      k += SgradNi * Grad[j][ci];
                    (*tangent)(i, j) += k * JxW;
                  }
              }
        }
      return jmin;
    }

    template <int dim>
    void
    Solid<dim>::write_output(const unsigned int step, const double time)
    {
      // the last good state may already be on disk (a failure right after
      // an output): do not record it twice
      if (n_outputs > 0 && step == last_output_step && time == last_output_time)
        return;
      if (!pvd)
        {
          output_parameters.create_directory();
          pvd
            = std::make_unique<PVDRecord>(output_parameters.file("solid.pvd"));
        }
      TimerOutput::Scope scope(timer, "output");
      // cell averages of the Cauchy stress and of J
      const unsigned int          n_cells = triangulation.n_active_cells();
      const unsigned int          n_sigma = dim * (dim + 1) / 2;
      std::vector<Vector<double>> sigma(n_sigma, Vector<double>(n_cells));
      Vector<double>              J_cell(n_cells), subdomain(n_cells);
      FEValues<dim>               fv(fe,
                       quadrature_formula,
                       update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>> grad_u(quadrature_formula.size());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fv[FEValuesExtractors::Vector(0)].get_function_gradients(u, grad_u);
            SymmetricTensor<2, dim> s;
            double                  Jsum = 0, vol = 0;
            for (unsigned int q = 0; q < grad_u.size(); ++q)
              {
                const Tensor<2, dim> F = deformation_gradient(grad_u[q]);
                const double         J = determinant(F);
                if (J > 0)
                  {
                    const Tensor<2, dim> S
                      = material->stress(symmetrize(transpose(F) * F));
                    s += symmetrize(F * S * transpose(F)) / J * fv.JxW(q);
                  }
                Jsum += J * fv.JxW(q);
                vol += fv.JxW(q);
              }
            const unsigned int c = cell->active_cell_index();
            unsigned int       k = 0;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j)
                sigma[k++][c] = s[i][j] / vol;
            J_cell[c]    = Jsum / vol;
            subdomain[c] = cell->subdomain_id();
          }
      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      std::vector<std::string> names(dim, "displacement");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim,
          DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(v,
                               std::vector<std::string>(dim, "velocity"),
                               DataOut<dim>::type_dof_data,
                               interpretation);
      const char  *xyz = "xyz";
      unsigned int k   = 0;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          data_out.add_data_vector(sigma[k++],
                                   std::string("stress_") + xyz[i] + xyz[j],
                                   DataOut<dim>::type_cell_data);
      data_out.add_data_vector(J_cell, "J", DataOut<dim>::type_cell_data);
      data_out.add_data_vector(subdomain,
                               "subdomain",
                               DataOut<dim>::type_cell_data);
      data_out.build_patches(degree);

      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
      const std::string  base    = "solid-" + Utilities::int_to_string(step, 4);
      std::string        record;
      if (n_ranks == 1)
        {
          std::ofstream out(output_parameters.file(base + ".vtu"));
          data_out.write_vtu(out);
          record = base + ".vtu";
        }
      else
        {
          const std::string piece
            = base + "." + Utilities::int_to_string(rank, 4) + ".vtu";
          std::ofstream out(output_parameters.file(piece));
          data_out.write_vtu(out);
          if (rank == 0)
            {
              std::vector<std::string> pieces;
              for (unsigned int r = 0; r < n_ranks; ++r)
                pieces.push_back(base + "." + Utilities::int_to_string(r, 4)
                                 + ".vtu");
              std::ofstream pout(output_parameters.file(base + ".pvtu"));
              data_out.write_pvtu_record(pout, pieces);
            }
          record = base + ".pvtu";
        }
      pvd->add(time, record);
      ++n_outputs;
      last_output_step = step;
      last_output_time = time;
    }

    template class Solid<2>;
    template class Solid<3>;

    IFEM_REGISTER_PROBLEM("solid",
                          "total-Lagrangian hyperelastic solid (statics, "
                          "Newmark dynamics)",
                          Solid)
  } // namespace solid
} // namespace ifem
