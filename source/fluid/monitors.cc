#include <ifem/base/exceptions.h>
#include <ifem/base/statistics.h>
#include <ifem/fluid/monitors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools_evaluate.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      const std::string section = "Monitors";

      /** Splits at @p sep and trims; keeps empty fields. */
      std::vector<std::string>
      split(const std::string &s, const char sep)
      {
        std::vector<std::string> out;
        std::string              field;
        std::istringstream       in(s);
        while (std::getline(in, field, sep))
          out.push_back(Utilities::trim(field));
        if (!s.empty() && s.back() == sep)
          out.emplace_back();
        return out;
      }

      /** The items of a ';'-separated list, empty items dropped. */
      std::vector<std::string>
      items_of(const std::string &s)
      {
        std::vector<std::string> out;
        for (const auto &item : split(s, ';'))
          if (!item.empty())
            out.push_back(item);
        return out;
      }

      InputError
      bad_item(const std::string &entry,
               const std::string &item,
               const std::string &why)
      {
        return InputError(section + "/" + entry + ": item '" + item + "' "
                          + why);
      }

      double
      to_double(const std::string &s, bool &ok)
      {
        const std::string t = Utilities::trim(s);
        if (t.empty())
          {
            ok = false;
            return 0;
          }
        char *end      = nullptr;
        errno          = 0;
        const double v = std::strtod(t.c_str(), &end);
        ok = (errno == 0 && end == t.c_str() + t.size() && std::isfinite(v));
        return v;
      }

      /** The comma-separated boundary ids of @p text (an item of @p entry),
          each once. */
      std::vector<types::boundary_id>
      boundary_ids_of(const std::string &text, const std::string &entry)
      {
        std::vector<types::boundary_id> ids;
        const std::string               value = Utilities::trim(text);
        if (value.empty())
          return ids;
        for (const auto &item : split(value, ','))
          {
            char      *end = nullptr;
            const auto id  = std::strtoul(item.c_str(), &end, 10);
            if (item.empty()
                || !std::isdigit(static_cast<unsigned char>(item[0]))
                || end != item.c_str() + item.size()
                || id >= numbers::internal_face_boundary_id)
              throw bad_item(entry, item, "is not a boundary id");
            if (std::find(ids.begin(), ids.end(), id) != ids.end())
              throw bad_item(entry, item, "is given twice");
            ids.push_back(id);
          }
        return ids;
      }

      /** The comma-separated boundary ids of @p entry, each once. */
      std::vector<types::boundary_id>
      parse_boundary_ids(ParameterHandler &prm, const std::string &entry)
      {
        return boundary_ids_of(prm.get(entry), entry);
      }

      template <int dim>
      Point<dim>
      to_point(const std::string &s,
               const std::string &entry,
               const std::string &item)
      {
        const auto coordinates = split(s, ',');
        if (coordinates.size() != dim)
          throw bad_item(entry,
                         item,
                         "has '" + s + "' where a point with "
                           + std::to_string(dim)
                           + " comma-separated coordinates is expected");
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          {
            bool ok = false;
            p[d]    = to_double(coordinates[d], ok);
            if (!ok)
              throw bad_item(entry,
                             item,
                             "has the coordinate '" + coordinates[d]
                               + "', which is not a number");
          }
        return p;
      }

      /** A probe name: letters, digits and '_' (it becomes a column name
          and a file name). */
      std::string
      to_name(const std::string &s,
              const std::string &entry,
              const std::string &item)
      {
        const std::string name = Utilities::trim(s);
        const bool        ok
          = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
              return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
            });
        if (!ok)
          throw bad_item(entry,
                         item,
                         "has the name '" + name
                           + "'; a name is a non-empty word of letters, "
                             "digits and '_'");
        return name;
      }

      template <int dim>
      std::string
      point_string(const Point<dim> &p)
      {
        std::ostringstream s;
        s << std::setprecision(10) << '(';
        for (unsigned int d = 0; d < dim; ++d)
          s << (d > 0 ? ", " : "") << p[d];
        s << ')';
        return s.str();
      }

      /** The FESystem layout the monitors expect; throws otherwise. */
      template <int dim>
      void
      check_element(const DoFHandler<dim> &dof_handler)
      {
        AssertThrow(dof_handler.get_fe().n_components() == dim + 1,
                    ExcMessage("The fluid monitors need a DoFHandler with "
                               "dim velocity components and one pressure "
                               "component."));
      }

      /** Throws InputError if no boundary face carries one of @p ids. */
      template <int dim>
      void
      check_boundary_ids(const DoFHandler<dim>                 &dof_handler,
                         const std::vector<types::boundary_id> &ids,
                         const std::string &entry = "Force boundary ids")
      {
        if (ids.empty())
          return;
        std::vector<unsigned int> n_faces(ids.size(), 0);
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && cell->at_boundary())
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary())
                for (unsigned int i = 0; i < ids.size(); ++i)
                  if (face->boundary_id() == ids[i])
                    ++n_faces[i];
        std::vector<unsigned int> n_global(ids.size(), 0);
        Utilities::MPI::sum(n_faces, dof_handler.get_communicator(), n_global);
        for (unsigned int i = 0; i < ids.size(); ++i)
          if (n_global[i] == 0)
            throw InputError(section + "/" + entry
                             + ": the mesh has no boundary face with id "
                             + std::to_string(ids[i]));
      }
    } // namespace



    template <int dim>
    void
    Monitors<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection(section);
      prm.declare_entry("Force boundary ids",
                        "",
                        Patterns::Anything(),
                        "Comma-separated boundary ids of the body whose "
                        "force the fluid exerts: columns drag, lift (and "
                        "lift_z in 3d), cD, cL (and cL_z). Empty: off.");
      prm.declare_entry("Force method",
                        "variational",
                        Patterns::Selection("variational|surface"),
                        "variational: minus the momentum residual tested "
                        "with a function that is e_k at the velocity DoFs "
                        "on the force boundaries (accurate for Q1); "
                        "surface: the integral of sigma n on them.");
      prm.declare_entry("Reference velocity",
                        "1",
                        Patterns::Double(0),
                        "U in cD = 2 drag / (rho U^2 A), cL likewise.");
      prm.declare_entry("Reference length",
                        "1",
                        Patterns::Double(0),
                        "The body size D (the default of the area).");
      prm.declare_entry("Reference area",
                        "",
                        Patterns::Anything(),
                        "A in cD = 2 drag / (rho U^2 A): empty means the "
                        "Reference length (2d, per unit depth); D*H in 3d.");
      prm.declare_entry(
        "Effective viscosity walls",
        "",
        Patterns::Anything(),
        "Two boundary ids, the plane parallel walls of a shear cell: column "
        "mu_eff = gap (F_a - F_b) . t / (2 A |U_b - U_a|) (Eq. 23 of the "
        "paper), with the walls' forces F, area A, distance gap and mean "
        "velocities U from the mesh and the solution. Empty: off.");
      prm.declare_entry("Flux boundaries",
                        "",
                        Patterns::Anything(),
                        "'NAME: id, id, ...; NAME2: ...': column flux_NAME = "
                        "int u . n ds over the boundary faces with these "
                        "ids, n the fluid's outward normal (an outlet's "
                        "flux is positive). Empty: off.");
      prm.declare_entry("Pressure difference points",
                        "",
                        Patterns::Anything(),
                        "'x1,y1[,z1] ; x2,y2[,z2]': column dp = p(P1) - "
                        "p(P2). Empty: off.");
      prm.declare_entry("Point probes",
                        "",
                        Patterns::Anything(),
                        "'NAME: x,y[,z]; NAME2: ...': columns NAME_u, "
                        "NAME_v, (NAME_w), NAME_p.");
      prm.declare_entry("Line probes",
                        "",
                        Patterns::Anything(),
                        "'NAME: x0,y0[,z0] : x1,y1[,z1] : n ; ...': NAME.csv "
                        "with n equally spaced points from the first to the "
                        "second point, columns x, y, (z), u, v, (w), p.");
      prm.leave_subsection();
    }



    template <int dim>
    void
    Monitors<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection(section);

      force_boundary_ids = parse_boundary_ids(prm, "Force boundary ids");
      viscosity_walls    = parse_boundary_ids(prm, "Effective viscosity walls");
      if (!viscosity_walls.empty() && viscosity_walls.size() != 2)
        throw InputError(section
                         + "/Effective viscosity walls: two boundary ids "
                           "(the two walls of the shear cell) are expected, "
                           "not "
                         + std::to_string(viscosity_walls.size()));

      force_method       = prm.get("Force method") == "surface"
                             ? ForceMethod::surface
                             : ForceMethod::variational;
      reference_velocity = prm.get_double("Reference velocity");
      reference_length   = prm.get_double("Reference length");
      {
        const std::string area = Utilities::trim(prm.get("Reference area"));
        if (area.empty())
          reference_area = reference_length;
        else
          {
            bool ok        = false;
            reference_area = to_double(area, ok);
            if (!ok || reference_area <= 0)
              throw InputError(section + "/Reference area: '" + area
                               + "' is not a positive number");
          }
      }
      if (!force_boundary_ids.empty())
        {
          if (!(reference_velocity > 0))
            throw InputError(section
                             + "/Reference velocity must be positive for the "
                               "coefficients cD, cL");
          if (!(reference_area > 0))
            throw InputError(section
                             + "/Reference area (or Reference length) must be "
                               "positive for the coefficients cD, cL");
        }

      // Pressure difference points
      {
        const std::string entry = "Pressure difference points";
        const std::string value = Utilities::trim(prm.get(entry));
        pressure_difference     = !value.empty();
        if (pressure_difference)
          {
            const auto parts = split(value, ';');
            if (parts.size() != 2)
              throw InputError(section + "/" + entry + ": '" + value
                               + "' is not two points 'x1,y1 ; x2,y2'");
            for (unsigned int i = 0; i < 2; ++i)
              pressure_points[i] = to_point<dim>(parts[i], entry, parts[i]);
          }
      }

      // Flux boundaries
      {
        const std::string entry = "Flux boundaries";
        fluxes.clear();
        std::set<std::string> names;
        for (const auto &item : items_of(prm.get(entry)))
          {
            const auto parts = split(item, ':');
            if (parts.size() != 2)
              throw bad_item(entry, item, "is not 'NAME: id, id, ...'");
            Flux flux;
            flux.name = to_name(parts[0], entry, item);
            flux.ids  = boundary_ids_of(parts[1], entry);
            if (flux.ids.empty())
              throw bad_item(entry, item, "has no boundary id");
            if (!names.insert(flux.name).second)
              throw bad_item(entry,
                             item,
                             "repeats the name '" + flux.name + "'");
            fluxes.push_back(flux);
          }
      }

      std::set<std::string> columns;

      // Point probes
      {
        const std::string entry = "Point probes";
        point_probes.clear();
        for (const auto &item : items_of(prm.get(entry)))
          {
            const auto parts = split(item, ':');
            if (parts.size() != 2)
              throw bad_item(entry, item, "is not 'NAME: x,y[,z]'");
            PointProbe probe;
            probe.name  = to_name(parts[0], entry, item);
            probe.point = to_point<dim>(parts[1], entry, item);
            if (!columns.insert(probe.name).second)
              throw bad_item(entry,
                             item,
                             "repeats the name '" + probe.name + "'");
            point_probes.push_back(probe);
          }
      }

      // Line probes
      {
        const std::string entry = "Line probes";
        line_probes.clear();
        std::set<std::string> names;
        for (const auto &item : items_of(prm.get(entry)))
          {
            const auto parts = split(item, ':');
            if (parts.size() != 4)
              throw bad_item(entry,
                             item,
                             "is not 'NAME: x0,y0[,z0] : x1,y1[,z1] : n'");
            LineProbe probe;
            probe.name     = to_name(parts[0], entry, item);
            probe.start    = to_point<dim>(parts[1], entry, item);
            probe.end      = to_point<dim>(parts[2], entry, item);
            char      *end = nullptr;
            const long n   = std::strtol(parts[3].c_str(), &end, 10);
            if (parts[3].empty() || end != parts[3].c_str() + parts[3].size()
                || n < 2 || n > 10000000)
              throw bad_item(entry,
                             item,
                             "has '" + parts[3]
                               + "' where the number of points (an integer "
                                 ">= 2) is expected");
            probe.n_points = n;
            if (!names.insert(probe.name).second)
              throw bad_item(entry,
                             item,
                             "repeats the name '" + probe.name + "'");
            line_probes.push_back(probe);
          }
      }

      prm.leave_subsection();
    }



    template <int dim>
    void
    Monitors<dim>::collect_points(std::vector<Point<dim>>  &points,
                                  std::vector<std::string> &what) const
    {
      points.clear();
      what.clear();
      if (pressure_difference)
        for (unsigned int i = 0; i < 2; ++i)
          {
            points.push_back(pressure_points[i]);
            what.push_back(section + "/Pressure difference points: point "
                           + std::to_string(i + 1));
          }
      for (const auto &probe : point_probes)
        {
          points.push_back(probe.point);
          what.push_back(section + "/Point probes: probe '" + probe.name + "'");
        }
    }



    template <int dim>
    std::vector<Tensor<1, dim + 1>>
    Monitors<dim>::point_values(const Mapping<dim>    &mapping,
                                const DoFHandler<dim> &dof_handler,
                                const TrilinosWrappers::MPI::Vector &solution,
                                const std::vector<Point<dim>>       &points,
                                const std::vector<std::string>      &what)
    {
      check_element(dof_handler);
      AssertDimension(points.size(), what.size());
      if (points.empty())
        return {};

      // RemotePointEvaluation finds, on every rank, the cells (on whichever
      // rank owns them) that hold each point, and averages the values of all
      // cells that share a point on a face or vertex, so the result does not
      // depend on the partition.
      Utilities::MPI::RemotePointEvaluation<dim> evaluation;
      evaluation.reinit(points, dof_handler.get_triangulation(), mapping);
      for (unsigned int i = 0; i < points.size(); ++i)
        if (!evaluation.point_found(i))
          throw InputError(what[i] + ": the point " + point_string(points[i])
                           + " is outside the fluid domain");
      return VectorTools::point_values<dim + 1>(evaluation,
                                                dof_handler,
                                                solution);
    }



    template <int dim>
    struct Monitors<dim>::PointCache
    {
      const Triangulation<dim>                       *triangulation = nullptr;
      const Mapping<dim>                             *mapping       = nullptr;
      std::vector<Point<dim>>                         points;
      bool                                            valid = false;
      Utilities::MPI::RemotePointEvaluation<dim>      evaluation;
      std::vector<boost::signals2::scoped_connection> connections;
    };



    template <int dim>
    std::vector<Tensor<1, dim + 1>>
    Monitors<dim>::cached_point_values(
      const Mapping<dim>                  &mapping,
      const DoFHandler<dim>               &dof_handler,
      const TrilinosWrappers::MPI::Vector &solution,
      const std::vector<Point<dim>>       &points,
      const std::vector<std::string>      &what) const
    {
      check_element(dof_handler);
      const auto &tria = dof_handler.get_triangulation();
      // The decision to set up again depends only on data that are the same
      // on all ranks (the signals fire on all ranks), so all ranks take part
      // in the collective reinit() together.
      if (!point_cache || !point_cache->valid
          || point_cache->triangulation != &tria
          || point_cache->mapping != &mapping || point_cache->points != points)
        {
          auto cache           = std::make_shared<PointCache>();
          cache->triangulation = &tria;
          cache->mapping       = &mapping;
          cache->points        = points;
          cache->evaluation.reinit(points, tria, mapping);
          for (unsigned int i = 0; i < points.size(); ++i)
            if (!cache->evaluation.point_found(i))
              throw InputError(what[i] + ": the point "
                               + point_string(points[i])
                               + " is outside the fluid domain");
          PointCache *raw     = cache.get();
          const auto  dropped = [raw]() { raw->valid = false; };
          auto       &signals = const_cast<Triangulation<dim> &>(tria).signals;
          cache->connections.emplace_back(signals.any_change.connect(dropped));
          cache->connections.emplace_back(
            signals.mesh_movement.connect(dropped));
          cache->connections.emplace_back(
            signals.post_distributed_repartition.connect(dropped));
          cache->connections.emplace_back(
            signals.post_distributed_load.connect(dropped));
          cache->valid = true;
          point_cache  = cache;
        }
      return VectorTools::point_values<dim + 1>(point_cache->evaluation,
                                                dof_handler,
                                                solution);
    }



    template <int dim>
    void
    Monitors<dim>::check_points(const Mapping<dim>    &mapping,
                                const DoFHandler<dim> &dof_handler) const
    {
      check_boundary_ids(dof_handler, force_boundary_ids);
      check_boundary_ids(dof_handler,
                         viscosity_walls,
                         "Effective viscosity walls");
      for (const auto &flux : fluxes)
        check_boundary_ids(dof_handler, flux.ids, "Flux boundaries");
      std::vector<Point<dim>>  points;
      std::vector<std::string> what;
      collect_points(points, what);
      for (const auto &probe : line_probes)
        for (const auto &p : {probe.start, probe.end})
          {
            points.push_back(p);
            what.push_back(section + "/Line probes: probe '" + probe.name
                           + "'");
          }
      if (points.empty())
        return;
      Utilities::MPI::RemotePointEvaluation<dim> evaluation;
      evaluation.reinit(points, dof_handler.get_triangulation(), mapping);
      for (unsigned int i = 0; i < points.size(); ++i)
        if (!evaluation.point_found(i))
          throw InputError(what[i] + ": the point " + point_string(points[i])
                           + " is outside the fluid domain");
    }



    template <int dim>
    Tensor<1, dim>
    Monitors<dim>::surface_force(
      const Mapping<dim>                    &mapping,
      const DoFHandler<dim>                 &dof_handler,
      const TrilinosWrappers::MPI::Vector   &solution,
      const double                           mu,
      const std::vector<types::boundary_id> &ids) const
    {
      const auto                      &fe = dof_handler.get_fe();
      const QGauss<dim - 1>            quadrature(fe.degree + 2);
      FEFaceValues<dim>                fe_face_values(mapping,
                                       fe,
                                       quadrature,
                                       update_values | update_gradients
                                         | update_normal_vectors
                                         | update_JxW_values);
      const FEValuesExtractors::Vector velocities(0);
      const FEValuesExtractors::Scalar pressure(dim);
      std::vector<Tensor<2, dim>>      grad_u(quadrature.size());
      std::vector<double>              p(quadrature.size());

      Tensor<1, dim> force;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->at_boundary())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && std::find(ids.begin(),
                             ids.end(),
                             cell->face(f)->boundary_id())
                     != ids.end())
              {
                fe_face_values.reinit(cell, f);
                fe_face_values[velocities].get_function_gradients(solution,
                                                                  grad_u);
                fe_face_values[pressure].get_function_values(solution, p);
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  {
                    const Tensor<2, dim> sigma
                      = -p[q] * unit_symmetric_tensor<dim>()
                        + mu * (grad_u[q] + transpose(grad_u[q]));
                    // the normal of the fluid points into the body
                    force -= sigma * fe_face_values.normal_vector(q)
                             * fe_face_values.JxW(q);
                  }
              }
      return Utilities::MPI::sum(force, dof_handler.get_communicator());
    }



    template <int dim>
    Tensor<1, dim>
    Monitors<dim>::variational_force(
      const Mapping<dim>                    &mapping,
      const DoFHandler<dim>                 &dof_handler,
      const TrilinosWrappers::MPI::Vector   &solution,
      const TrilinosWrappers::MPI::Vector   *time_derivative,
      const double                           rho,
      const double                           mu,
      const std::vector<types::boundary_id> &ids) const
    {
      const MPI_Comm comm  = dof_handler.get_communicator();
      const auto    &fe    = dof_handler.get_fe();
      const IndexSet owned = dof_handler.locally_owned_dofs();
      IndexSet       relevant;
      DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);

      // The DoF values of w: 1 at the velocity DoFs on the force boundaries.
      // The owner of a DoF sees all cells around it (own or ghost), so it
      // sees every boundary face the DoF is on.
      TrilinosWrappers::MPI::Vector        marker(owned, comm);
      std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if ((cell->is_locally_owned() || cell->is_ghost())
            && cell->at_boundary())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary()
                && std::find(ids.begin(),
                             ids.end(),
                             cell->face(f)->boundary_id())
                     != ids.end())
              {
                cell->face(f)->get_dof_indices(face_dofs);
                for (unsigned int i = 0; i < face_dofs.size(); ++i)
                  if (fe.face_system_to_component_index(i).first < dim
                      && owned.is_element(face_dofs[i]))
                    marker[face_dofs[i]] = 1.;
              }
      marker.compress(VectorOperation::insert);

      // At hanging nodes w takes the values its constraints give, so that w
      // is a conforming finite element function.
      if (dof_handler.get_triangulation().has_hanging_nodes())
        {
          AffineConstraints<double> hanging_nodes(relevant);
          DoFTools::make_hanging_node_constraints(dof_handler, hanging_nodes);
          hanging_nodes.close();
          hanging_nodes.distribute(marker);
        }
      TrilinosWrappers::MPI::Vector w(owned, relevant, comm);
      w = marker;

      const QGauss<dim>                    quadrature(fe.degree + 2);
      FEValues<dim>                        fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients
                                | update_JxW_values);
      const FEValuesExtractors::Vector     velocities(0);
      const FEValuesExtractors::Scalar     pressure(dim);
      const unsigned int                   n_q = quadrature.size();
      std::vector<Tensor<1, dim>>          u(n_q), dudt(n_q);
      std::vector<Tensor<2, dim>>          grad_u(n_q);
      std::vector<double>                  p(n_q);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<double>                  w_local(fe.n_dofs_per_cell());

      Tensor<1, dim> force;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dofs);
            bool any = false;
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                w_local[i] = fe.system_to_component_index(i).first < dim
                               ? w[dofs[i]]
                               : 0.;
                any        = any || w_local[i] != 0.;
              }
            if (!any)
              continue;

            fe_values.reinit(cell);
            fe_values[velocities].get_function_values(solution, u);
            fe_values[velocities].get_function_gradients(solution, grad_u);
            fe_values[pressure].get_function_values(solution, p);
            if (time_derivative != nullptr)
              fe_values[velocities].get_function_values(*time_derivative, dudt);
            else
              std::fill(dudt.begin(), dudt.end(), Tensor<1, dim>());

            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Tensor<1, dim> inertia
                  = rho * (dudt[q] + grad_u[q] * u[q]);
                const Tensor<2, dim> viscous
                  = mu * (grad_u[q] + transpose(grad_u[q]));
                for (unsigned int i = 0; i < dofs.size(); ++i)
                  if (w_local[i] != 0.)
                    {
                      const unsigned int k
                        = fe.system_to_component_index(i).first;
                      // w = w_i phi_i e_k: only component k is non-zero
                      const double         phi = fe_values.shape_value(i, q);
                      const Tensor<1, dim> grad_phi
                        = fe_values.shape_grad(i, q);
                      const double residual = inertia[k] * phi
                                              + viscous[k] * grad_phi
                                              - p[q] * grad_phi[k];
                      force[k] -= w_local[i] * residual * fe_values.JxW(q);
                    }
              }
          }
      return Utilities::MPI::sum(force, comm);
    }



    template <int dim>
    Tensor<1, dim>
    Monitors<dim>::boundary_force(
      const Mapping<dim>                    &mapping,
      const DoFHandler<dim>                 &dof_handler,
      const TrilinosWrappers::MPI::Vector   &solution,
      const TrilinosWrappers::MPI::Vector   *time_derivative,
      const double                           rho,
      const double                           mu,
      const std::vector<types::boundary_id> &ids) const
    {
      if (force_method == ForceMethod::surface)
        return surface_force(mapping, dof_handler, solution, mu, ids);
      return variational_force(mapping,
                               dof_handler,
                               solution,
                               time_derivative,
                               rho,
                               mu,
                               ids);
    }



    template <int dim>
    Tensor<1, dim>
    Monitors<dim>::compute_force(
      const Mapping<dim>                  &mapping,
      const DoFHandler<dim>               &dof_handler,
      const TrilinosWrappers::MPI::Vector &solution,
      const TrilinosWrappers::MPI::Vector *time_derivative,
      const double                         rho,
      const double                         mu) const
    {
      check_element(dof_handler);
      if (force_boundary_ids.empty())
        return Tensor<1, dim>();
      check_boundary_ids(dof_handler, force_boundary_ids);
      return boundary_force(mapping,
                            dof_handler,
                            solution,
                            time_derivative,
                            rho,
                            mu,
                            force_boundary_ids);
    }



    template <int dim>
    void
    Monitors<dim>::evaluate(
      const Mapping<dim>                  &mapping,
      const DoFHandler<dim>               &dof_handler,
      const TrilinosWrappers::MPI::Vector &solution,
      const TrilinosWrappers::MPI::Vector *time_derivative,
      const double                         rho,
      const double                         mu,
      Statistics                          &stats) const
    {
      if (!force_boundary_ids.empty())
        {
          const Tensor<1, dim> force    = compute_force(mapping,
                                                     dof_handler,
                                                     solution,
                                                     time_derivative,
                                                     rho,
                                                     mu);
          const char          *names[3] = {"drag", "lift", "lift_z"};
          const char          *coefficient_names[3] = {"cD", "cL", "cL_z"};
          for (unsigned int d = 0; d < dim; ++d)
            stats.add_value(names[d], force[d]);
          const double scale = 2.
                               / (rho * reference_velocity * reference_velocity
                                  * reference_area);
          for (unsigned int d = 0; d < dim; ++d)
            stats.add_value(coefficient_names[d], scale * force[d]);
        }

      if (!viscosity_walls.empty())
        stats.add_value("mu_eff",
                        compute_effective_viscosity(mapping,
                                                    dof_handler,
                                                    solution,
                                                    time_derivative,
                                                    rho,
                                                    mu));

      for (const auto &flux : fluxes)
        stats.add_value("flux_" + flux.name,
                        compute_flux(mapping, dof_handler, solution, flux.ids));

      std::vector<Point<dim>>  points;
      std::vector<std::string> what;
      collect_points(points, what);
      if (points.empty())
        return;
      const auto values
        = cached_point_values(mapping, dof_handler, solution, points, what);

      unsigned int next = 0;
      if (pressure_difference)
        {
          stats.add_value("dp", values[0][dim] - values[1][dim]);
          next = 2;
        }
      const char *suffix[4] = {"_u", "_v", "_w", "_p"};
      for (const auto &probe : point_probes)
        {
          const auto &value = values[next++];
          for (unsigned int d = 0; d < dim; ++d)
            stats.add_value(probe.name + suffix[d], value[d]);
          stats.add_value(probe.name + suffix[3], value[dim]);
        }
    }



    template <int dim>
    void
    Monitors<dim>::write_line_probes(
      const Mapping<dim>                  &mapping,
      const DoFHandler<dim>               &dof_handler,
      const TrilinosWrappers::MPI::Vector &solution,
      const std::string                   &directory) const
    {
      if (line_probes.empty())
        return;

      // all lines in one search
      std::vector<Point<dim>>  points;
      std::vector<std::string> what;
      for (const auto &probe : line_probes)
        for (unsigned int i = 0; i < probe.n_points; ++i)
          {
            const double s = static_cast<double>(i) / (probe.n_points - 1);
            points.push_back(probe.start + s * (probe.end - probe.start));
            what.push_back(section + "/Line probes: probe '" + probe.name
                           + "'");
          }
      const auto values
        = point_values(mapping, dof_handler, solution, points, what);

      if (Utilities::MPI::this_mpi_process(dof_handler.get_communicator()) != 0)
        return;
      const char  *coordinates[3] = {"x", "y", "z"};
      const char  *components[3]  = {"u", "v", "w"};
      unsigned int next           = 0;
      for (const auto &probe : line_probes)
        {
          const std::string filename
            = (directory.empty() ? std::string(".") : directory) + "/"
              + probe.name + ".csv";
          std::ofstream out(filename);
          if (!out)
            throw InputError(section + "/Line probes: cannot write '" + filename
                             + "'");
          for (unsigned int d = 0; d < dim; ++d)
            out << coordinates[d] << ',';
          for (unsigned int d = 0; d < dim; ++d)
            out << components[d] << ',';
          out << "p\n" << std::setprecision(10);
          for (unsigned int i = 0; i < probe.n_points; ++i, ++next)
            {
              for (unsigned int d = 0; d < dim; ++d)
                out << points[next][d] << ',';
              for (unsigned int d = 0; d <= dim; ++d)
                out << values[next][d] << (d < dim ? "," : "\n");
            }
        }
    }



    template class Monitors<2>;
    template class Monitors<3>;
  } // namespace fluid
} // namespace ifem
