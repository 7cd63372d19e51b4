#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/solid/solid_parameters.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include <Amesos.h>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      template <int dim>
      std::vector<typename SolidParameters<dim>::BoundaryItem>
      parse_boundary_list(const std::string &text,
                          const std::string &entry,
                          const unsigned int n_components)
      {
        std::vector<typename SolidParameters<dim>::BoundaryItem> list;
        for (const auto &item : Utilities::split_string_list(text, '|'))
          {
            if (Utilities::trim(item).empty())
              continue;
            const auto parts = Utilities::split_string_list(item, ':');
            if (parts.size() < 2 || parts.size() > 3)
              throw InputError(entry + ": cannot read '" + item
                               + "' (expected 'id : expressions [: mask]')");
            typename SolidParameters<dim>::BoundaryItem bf;
            try
              {
                bf.id = Utilities::string_to_int(parts[0]);
              }
            catch (...)
              {
                throw InputError(entry + ": '" + parts[0]
                                 + "' is not a boundary id");
              }
            // parsed here only to check it; the Solid makes its own
            make_function<dim>(parts[1], n_components, entry);
            bf.expressions = parts[1];
            std::vector<bool> mask(dim, parts.size() == 2);
            if (parts.size() == 3)
              {
                if (n_components != dim)
                  throw InputError(entry + ": a mask is not allowed in '" + item
                                   + "'");
                for (const char c : parts[2])
                  {
                    const int d = c == 'x'   ? 0
                                  : c == 'y' ? 1
                                  : c == 'z' ? 2
                                             : -1;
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
        return list;
      }

      template <int dim>
      std::vector<typename SolidParameters<dim>::MonitorPoint>
      parse_monitor_points(const std::string &text)
      {
        std::vector<typename SolidParameters<dim>::MonitorPoint> points;
        for (const auto &item : Utilities::split_string_list(text, ';'))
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
            points.push_back({parts[0], p});
          }
        return points;
      }

      // The value of `Section/Sub/entry` below the current level.
      std::string
      get_path(ParameterHandler &prm, const std::string &path)
      {
        const auto parts = Utilities::split_string_list(path, '/');
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          prm.enter_subsection(parts[i]);
        const std::string value = prm.get(parts.back());
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          prm.leave_subsection();
        return value;
      }

      std::string
      normalized(const std::string &s)
      {
        std::string r;
        for (const char c : s)
          if (!std::isspace(static_cast<unsigned char>(c)))
            r += std::tolower(static_cast<unsigned char>(c));
        if (r == "yes")
          return "true";
        if (r == "no")
          return "false";
        return r;
      }

      bool
      same_item(const std::string &a, const std::string &b)
      {
        if (normalized(a) == normalized(b))
          return true;
        try
          {
            return Utilities::string_to_double(a)
                   == Utilities::string_to_double(b);
          }
        catch (...)
          {
            return false;
          }
      }

      // Equal as numbers or as text, item by item of a ';'-list whose
      // missing trailing items are 0 (the vector functions' defaults).
      bool
      same_value(const std::string &a, const std::string &b)
      {
        auto              x = Utilities::split_string_list(a, ';');
        auto              y = Utilities::split_string_list(b, ';');
        const std::size_t n = std::max(x.size(), y.size());
        if (x.size() != y.size() && (x.size() <= 1 || y.size() <= 1))
          return same_item(a, b);
        x.resize(n, "0");
        y.resize(n, "0");
        for (std::size_t i = 0; i < n; ++i)
          if (!same_item(x[i], y[i]))
            return false;
        return true;
      }

      // Entries the FSI driver never reads (SolidParameters::
      // set_entries_unused_in_fsi()).
      const std::vector<std::string> &
      entries_unused_in_fsi()
      {
        static const std::vector<std::string> entries
          = {"Solid/Gravity",
             "Solid/Initial velocity",
             "Solid/Time integration/Scheme",
             "Solid/Time integration/Spectral radius",
             "Solid/Time integration/Load steps",
             "Solid/Time integration/Max step halvings",
             "Solid/Time integration/Time step",
             "Solid/Time integration/End time",
             "Solid/Time integration/Beta",
             "Solid/Time integration/Gamma",
             "Solid/Solver/Max Newton iterations",
             "Solid/Solver/Newton relative tolerance",
             "Solid/Solver/Newton absolute tolerance",
             "Solid/Solver/Linear solver",
             "Solid/Solver/Direct solver type",
             "Solid/Solver/Linear tolerance",
             "Output/Output directory",
             "Output/Output interval",
             "Output/Write fields"};
        return entries;
      }

      void
      declare_time_integration(ParameterHandler &prm)
      {
        prm.enter_subsection("Time integration");
        prm.declare_entry("Scheme",
                          "static",
                          Patterns::Selection(
                            "static|newmark|generalized-alpha"),
                          "static: load steps with Newton; newmark: dynamics "
                          "with the Newmark rule (Beta, Gamma; 1/4, 1/2 is "
                          "the energy-conserving average acceleration); "
                          "generalized-alpha: Chung-Hulbert with the given "
                          "Spectral radius (1: no numerical dissipation).");
        prm.declare_entry("Spectral radius",
                          "1",
                          Patterns::Double(0., 1.),
                          "rho_infinity of generalized-alpha: alpha_m = (2 "
                          "rho - 1) / (rho + 1), alpha_f = rho / (rho + 1), "
                          "and the second-order Beta, Gamma (those entries "
                          "are unused).");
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
      }

      void
      declare_solver(ParameterHandler &prm)
      {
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
      }
    } // namespace

    template <int dim>
    void
    SolidParameters<dim>::declare_parameters(ParameterHandler &prm)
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
      prm.declare_entry("Enclosed volume boundaries",
                        "",
                        Patterns::List(Patterns::Integer(0, 255)),
                        "Boundary ids of faces that close a volume: the "
                        "inner surface of a hollow cell (its cavity) or an "
                        "outer surface (the volume inside it); gives "
                        "statistics.csv columns NAME_enclosed_volume (the "
                        "current volume, area in 2d) and "
                        "NAME_enclosed_volume_change (relative to the "
                        "reference configuration).");
      declare_time_integration(prm);
      declare_solver(prm);
      prm.leave_subsection();
    }

    template <int dim>
    void
    SolidParameters<dim>::parse_parameters(ParameterHandler &prm)
    {
      {
        std::ostringstream os;
        prm.print_parameters(os, ParameterHandler::PRM);
        parameter_text = os.str();
      }
      fsi_unused_entries.clear();
      for (const auto &path : entries_unused_in_fsi())
        fsi_unused_entries.emplace_back(path, get_path(prm, path));

      prm.enter_subsection("Mesh");
      mesh.parse_parameters(prm);
      prm.leave_subsection();
      output.parse_parameters(prm);

      prm.enter_subsection("Solid");
      material.parse_parameters(prm, "Solid");
      degree  = prm.get_integer("Finite element degree");
      density = prm.get_double("Density");

      // dim expressions; in 2d the first two of three
      const auto vector_function = [&](const std::string &entry) {
        std::string text  = prm.get(entry);
        auto        parts = Utilities::split_string_list(text, ';');
        if (parts.size() == 3 && dim == 2)
          text = parts[0] + ";" + parts[1];
        make_function<dim>(text, dim, "Solid/" + entry);
        return text;
      };
      gravity              = vector_function("Gravity");
      initial_displacement = vector_function("Initial displacement");
      initial_velocity     = vector_function("Initial velocity");
      mesh_transformation.clear();
      if (!Utilities::trim(prm.get("Mesh transformation")).empty())
        {
          mesh_transformation = prm.get("Mesh transformation");
          make_function<dim>(mesh_transformation,
                             dim,
                             "Solid/Mesh transformation");
        }
      dirichlet      = parse_boundary_list<dim>(prm.get("Dirichlet boundaries"),
                                           "Solid/Dirichlet boundaries",
                                           dim);
      traction       = parse_boundary_list<dim>(prm.get("Traction boundaries"),
                                          "Solid/Traction boundaries",
                                          dim);
      pressure       = parse_boundary_list<dim>(prm.get("Pressure boundaries"),
                                          "Solid/Pressure boundaries",
                                          1);
      monitor_points = parse_monitor_points<dim>(prm.get("Monitor points"));
      enclosed_volume_boundaries.clear();
      for (const auto &id :
           Utilities::split_string_list(prm.get("Enclosed volume boundaries")))
        enclosed_volume_boundaries.push_back(Utilities::string_to_int(id));

      prm.enter_subsection("Time integration");
      scheme            = prm.get("Scheme");
      spectral_radius   = prm.get_double("Spectral radius");
      load_steps        = prm.get_integer("Load steps");
      max_step_halvings = prm.get_integer("Max step halvings");
      time_step         = prm.get_double("Time step");
      end_time          = prm.get_double("End time");
      beta              = prm.get_double("Beta");
      gamma             = prm.get_double("Gamma");
      prm.leave_subsection();
      if (scheme != "static" && !(time_step > 0))
        throw InputError("Solid/Time integration/Time step must be positive");
      if (scheme == "newmark" && !(beta > 0))
        throw InputError("Solid/Time integration/Beta must be positive (an "
                         "implicit Newmark scheme)");

      prm.enter_subsection("Solver");
      max_newton_iterations     = prm.get_integer("Max Newton iterations");
      newton_relative_tolerance = prm.get_double("Newton relative tolerance");
      newton_absolute_tolerance = prm.get_double("Newton absolute tolerance");
      linear_solver             = prm.get("Linear solver");
      direct_solver_type        = prm.get("Direct solver type");
      if (!Amesos().Query(direct_solver_type))
        throw InputError("Solid/Solver/Direct solver type = "
                         + direct_solver_type
                         + ": this Trilinos has no such Amesos solver "
                           "(Amesos_Klu is always there)");
      linear_tolerance = prm.get_double("Linear tolerance");
      prm.leave_subsection();
      prm.leave_subsection();

      if (linear_solver == "cg" && !pressure.empty())
        throw InputError("Solid/Solver/Linear solver = cg needs a symmetric "
                         "tangent; a follower pressure makes it "
                         "non-symmetric: use gmres or direct");
    }

    template <int dim>
    std::vector<std::string>
    SolidParameters<dim>::set_entries_unused_in_fsi() const
    {
      // A freshly declared handler holds the defaults.
      ParameterHandler defaults;
      declare_parameters(defaults);
      std::vector<std::string> set;
      for (const auto &[path, value] : fsi_unused_entries)
        if (!same_value(value, get_path(defaults, path)))
          set.push_back(path);
      return set;
    }

    template struct SolidParameters<2>;
    template struct SolidParameters<3>;

    template <int dim>
    Tensor<2, dim>
    Placement<dim>::rotation() const
    {
      Tensor<2, dim> R;
      if constexpr (dim == 2)
        {
          const double c = std::cos(angles[0]), s = std::sin(angles[0]);
          R[0][0] = c;
          R[0][1] = -s;
          R[1][0] = s;
          R[1][1] = c;
        }
      else
        {
          // R = R_z R_y R_x
          const auto about = [](const unsigned int axis, const double a) {
            Tensor<2, dim>     r;
            const unsigned int i = (axis + 1) % 3, j = (axis + 2) % 3;
            r[axis][axis] = 1.;
            r[i][i] = r[j][j] = std::cos(a);
            r[i][j]           = -std::sin(a);
            r[j][i]           = std::sin(a);
            return r;
          };
          R = about(2, angles[2]) * about(1, angles[1]) * about(0, angles[0]);
        }
      return R;
    }

    template <int dim>
    Point<dim>
    Placement<dim>::map(const Point<dim> &centroid, const Point<dim> &x) const
    {
      return position + rotation() * (x - centroid);
    }

    template <int dim>
    void
    Placement<dim>::apply(Triangulation<dim> &tria) const
    {
      const Point<dim> c = mesh_centroid(tria);
      GridTools::transform([&](const Point<dim> &x) { return map(c, x); },
                           tria);
    }

    template <int dim>
    Point<dim>
    mesh_centroid(const Triangulation<dim> &tria)
    {
      const MappingQ1<dim> mapping;
      const FE_Q<dim>      fe(1);
      const QGauss<dim>    quad(2);
      FEValues<dim>        fv(mapping,
                       fe,
                       quad,
                       update_quadrature_points | update_JxW_values);
      Tensor<1, dim>       moment;
      double               volume = 0;
      for (const auto &cell : tria.active_cell_iterators())
        {
          fv.reinit(cell);
          for (unsigned int q = 0; q < quad.size(); ++q)
            {
              moment += fv.JxW(q) * fv.quadrature_point(q);
              volume += fv.JxW(q);
            }
        }
      return Point<dim>(moment / volume);
    }

    template struct Placement<2>;
    template struct Placement<3>;
    template Point<2>
    mesh_centroid(const Triangulation<2> &);
    template Point<3>
    mesh_centroid(const Triangulation<3> &);
  } // namespace solid
} // namespace ifem
