#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>
#include <ifem/base/parameters.h>
#include <ifem/base/vessel.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <fstream>
#include <sstream>

#include "electrode_box.h"

namespace ifem
{
  std::string
  directory_of(const std::string &filename)
  {
    const auto slash = filename.rfind('/');
    return slash == std::string::npos ? std::string()
                                      : filename.substr(0, slash + 1);
  }

  void
  MeshParameters::declare_parameters(ParameterHandler  &prm,
                                     const std::string &default_generator,
                                     const std::string &default_arguments,
                                     const unsigned int default_refinements)
  {
    prm.declare_entry("Grid generator",
                      default_generator,
                      Patterns::Anything(),
                      "A deal.II GridGenerator function name, one of "
                      "ifem's (dfg_3d_channel, turek_hron_channel, "
                      "evans_fung, contraction, capillary, crescent, electrode_box: "
                      "include/ifem/base/mesh.h), or 'file' to read the "
                      "gmsh file of 'Mesh file'.");
    prm.declare_entry("Grid arguments",
                      default_arguments,
                      Patterns::Anything(),
                      "Arguments of the GridGenerator function, separated "
                      "by ':' (deal.II's generate_from_name_and_arguments).");
    prm.declare_entry("Mesh file",
                      "",
                      Patterns::Anything(),
                      "A gmsh .msh file, read if 'Grid generator = file'.");
    prm.declare_entry("Global refinements",
                      Utilities::to_string(default_refinements),
                      Patterns::Integer(0, 20),
                      "Number of global refinements of the coarse mesh.");
    prm.declare_entry("Local refinement boxes",
                      "",
                      Patterns::Anything(),
                      "';'-separated 'x0,y0[,z0] : x1,y1[,z1] : n': cells "
                      "whose centre is in the box get n more refinements.");
  }

  void
  MeshParameters::parse_parameters(ParameterHandler  &prm,
                                   const std::string &base_directory)
  {
    grid_generator     = prm.get("Grid generator");
    grid_arguments     = prm.get("Grid arguments");
    mesh_file          = prm.get("Mesh file");
    global_refinements = prm.get_integer("Global refinements");

    if (grid_generator == "file")
      {
        if (mesh_file.empty())
          throw InputError("Mesh/Grid generator = file, but 'Mesh file' "
                           "is empty");
        const std::string &base
          = base_directory.empty() ? input_directory() : base_directory;
        if (!std::ifstream(mesh_file) && mesh_file[0] != '/'
            && std::ifstream(base + mesh_file))
          mesh_file = base + mesh_file;
        if (!std::ifstream(mesh_file))
          throw InputError("Mesh file '" + mesh_file
                           + "' does not exist or cannot be read");
      }

    local_refinement_boxes.clear();
    for (const auto &item :
         Utilities::split_string_list(prm.get("Local refinement boxes"), ';'))
      {
        const auto parts = Utilities::split_string_list(item, ':');
        try
          {
            if (parts.size() != 3)
              throw std::invalid_argument("expected three ':' parts");
            Box box;
            box.lower = Utilities::string_to_double(
              Utilities::split_string_list(parts[0], ','));
            box.upper = Utilities::string_to_double(
              Utilities::split_string_list(parts[1], ','));
            box.levels = Utilities::string_to_int(parts[2]);
            if (box.lower.size() != box.upper.size() || box.lower.size() < 2)
              throw std::invalid_argument("corners of different dimension");
            local_refinement_boxes.push_back(box);
          }
        catch (const std::exception &)
          {
            throw InputError("Mesh/Local refinement boxes: cannot read '" + item
                             + "' (expected 'x0,y0 : x1,y1 : n')");
          }
      }
  }

  /**
   * The 2d channel merged with a block [x0, x1] x [0, 0.41] of @p x_steps
   * columns that joins it at x = @p join_x (x0 or x1), with the channel's
   * vertex heights on that line: the result is conforming.
   */
  void
  add_block_to_channel(const Triangulation<2>    &channel,
                       const double               x0,
                       const double               x1,
                       const double               join_x,
                       const std::vector<double> &x_steps,
                       Triangulation<2>          &result)
  {
    std::vector<double> ys;
    for (const auto &v : channel.get_vertices())
      if (std::abs(v[0] - join_x) < 1e-12)
        ys.push_back(v[1]);
    std::sort(ys.begin(), ys.end());
    std::vector<std::vector<double>> steps(2);
    steps[0] = x_steps;
    for (unsigned int i = 1; i < ys.size(); ++i)
      steps[1].push_back(ys[i] - ys[i - 1]);
    Triangulation<2> block;
    GridGenerator::subdivided_hyper_rectangle(block,
                                              steps,
                                              Point<2>(x0, 0.),
                                              Point<2>(x1, 0.41));
    // The block comes first when it lies upstream: the cells keep one fixed
    // order, on which existing checkpoints of these meshes rely.
    if (join_x == x1)
      GridGenerator::merge_triangulations(block, channel, result, 1e-12, true);
    else
      GridGenerator::merge_triangulations(channel, block, result, 1e-12, true);
  }

  /**
   * channel_with_cylinder's colorize ids on a 2.5 long channel of height
   * 0.41 (and depth 0.41 in 3d): 0 inflow (x = 0), 1 outflow (x = 2.5), 2
   * the cylinder round @p axis (radius 0.05), 3 the walls.
   */
  template <int dim>
  void
  set_channel_boundary_ids(Triangulation<dim> &tria, const Point<2> &axis)
  {
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const Point<dim> c    = face->center();
            bool             wall = c[1] < 1e-10 || c[1] > 0.41 - 1e-10;
            if (dim == 3)
              wall = wall || c[dim - 1] < 1e-10 || c[dim - 1] > 0.41 - 1e-10;
            if (c[0] < 1e-10)
              face->set_boundary_id(0);
            else if (c[0] > 2.5 - 1e-10)
              face->set_boundary_id(1);
            else if (!wall && std::hypot(c[0] - axis[0], c[1] - axis[1]) < 0.06)
              face->set_boundary_id(2);
            else
              face->set_boundary_id(3);
          }
  }

  void
  dfg_3d_channel(Triangulation<3>  &tria,
                 const double       shell_region_width,
                 const unsigned int n_shells,
                 const double       skewness)
  {
    // deal.II's 2d DFG channel [0, 2.2] x [0, 0.41] with the cylinder at
    // (0.2, 0.2), moved by 0.3 in x, and an inlet block [0, 0.3] x [0, 0.41]:
    // the benchmark's 2.5 long channel with the cylinder axis at x = 0.5.
    Triangulation<2> channel;
    GridGenerator::channel_with_cylinder(channel,
                                         shell_region_width,
                                         n_shells,
                                         skewness,
                                         false);
    GridTools::shift(Point<2>(0.3, 0.), channel);
    Triangulation<2> merged;
    add_block_to_channel(channel, 0., 0.3, 0.3, {0.15, 0.15}, merged);

    // Four cell layers over the height 0.41, as deal.II's 3d channel; the
    // cell and face manifold ids (0: the cylinder, 1: the transfinite
    // interpolation around it) come along.
    GridGenerator::extrude_triangulation(merged, 5, 0.41, tria, true);
    Tensor<1, 3> axis;
    axis[2] = 1.;
    tria.set_manifold(0, CylindricalManifold<3>(axis, Point<3>(0.5, 0.2, 0.)));
    TransfiniteInterpolationManifold<3> tfi;
    tfi.initialize(tria);
    tria.set_manifold(1, tfi);
    set_channel_boundary_ids(tria, Point<2>(0.5, 0.2));
  }

  void
  turek_hron_channel(Triangulation<2>  &tria,
                     const double       shell_region_width,
                     const unsigned int n_shells,
                     const double       skewness)
  {
    // deal.II's DFG channel [0, 2.2] x [0, 0.41] (cylinder at (0.2, 0.2),
    // as in the benchmark) and an outlet block [2.2, 2.5] x [0, 0.41] with
    // cells of the channel's outflow width.
    Triangulation<2> channel;
    GridGenerator::channel_with_cylinder(channel,
                                         shell_region_width,
                                         n_shells,
                                         skewness,
                                         false);
    std::vector<double> xs;
    for (const auto &v : channel.get_vertices())
      if (std::abs(v[1]) < 1e-12)
        xs.push_back(v[0]);
    std::sort(xs.begin(), xs.end());
    const double       last_width = xs.back() - xs[xs.size() - 2];
    const unsigned int n_x
      = std::max(1, static_cast<int>(std::round(0.3 / last_width)));
    // the manifold ids of the channel (0: the cylinder faces, 1: the
    // transfinite cells around it) come along
    add_block_to_channel(channel,
                         2.2,
                         2.5,
                         2.2,
                         std::vector<double>(n_x, 0.3 / n_x),
                         tria);
    tria.set_manifold(0, PolarManifold<2>(Point<2>(0.2, 0.2)));
    TransfiniteInterpolationManifold<2> tfi;
    tfi.initialize(tria);
    tria.set_manifold(1, tfi);
    set_channel_boundary_ids(tria, Point<2>(0.2, 0.2));
  }

  template <int dim>
  void
  create_mesh(Triangulation<dim> &tria, const MeshParameters &params)
  {
    // The two channel generators take channel_with_cylinder's arguments.
    const auto channel_arguments = [&params](const std::string &name) {
      std::vector<double> a = {0.03, 2., 2.};
      if (!params.grid_arguments.empty())
        try
          {
            a = Utilities::string_to_double(
              Utilities::split_string_list(params.grid_arguments, ':'));
            if (a.size() != 3 || a[0] <= 0 || a[1] < 1 || a[2] <= 0)
              throw std::invalid_argument("");
          }
        catch (const std::exception &)
          {
            throw InputError("Mesh/Grid arguments = '" + params.grid_arguments
                             + "': " + name
                             + " takes 'shell region width : number of "
                               "shells : skewness' (e.g. 0.03 : 2 : 2.0)");
          }
      return a;
    };
    const auto wrong_dimension = [](const std::string &name, const int d) {
      return InputError("Mesh/Grid generator = " + name + " is a "
                        + std::to_string(d) + "d mesh; this is a "
                        + std::to_string(dim) + "d problem");
    };

    if (params.grid_generator == "turek_hron_channel")
      {
        if constexpr (dim != 2)
          throw wrong_dimension("turek_hron_channel", 2);
        else
          {
            const auto a = channel_arguments("turek_hron_channel");
            turek_hron_channel(tria,
                               a[0],
                               static_cast<unsigned int>(a[1]),
                               a[2]);
          }
      }
    else if (params.grid_generator == "dfg_3d_channel")
      {
        if constexpr (dim != 3)
          throw wrong_dimension("dfg_3d_channel", 3);
        else
          {
            const auto a = channel_arguments("dfg_3d_channel");
            dfg_3d_channel(tria, a[0], static_cast<unsigned int>(a[1]), a[2]);
          }
      }
    else if (params.grid_generator == "evans_fung")
      evans_fung_from_arguments(tria, params.grid_arguments);
    else if (params.grid_generator == "contraction"
             || params.grid_generator == "crescent")
      {
        if constexpr (dim != 2)
          throw wrong_dimension(params.grid_generator, 2);
        else
          vessel_mesh_from_arguments(tria,
                                     params.grid_generator,
                                     params.grid_arguments);
      }
    else if (params.grid_generator == "capillary")
      {
        if constexpr (dim != 3)
          throw wrong_dimension("capillary", 3);
        else
          capillary_from_arguments(tria, params.grid_arguments);
      }
    else if (params.grid_generator == "electrode_box")
      electrode_box_from_arguments(tria, params.grid_arguments);
    else if (params.grid_generator == "file")
      {
        GridIn<dim> grid_in(tria);
        try
          {
            grid_in.read(params.mesh_file);
          }
        catch (const std::exception &e)
          {
            throw InputError("cannot read the mesh file '" + params.mesh_file
                             + "': " + e.what());
          }
      }
    else
      {
        try
          {
            GridGenerator::generate_from_name_and_arguments(
              tria,
              params.grid_generator,
              params.grid_arguments);
          }
        catch (const std::exception &e)
          {
            std::string msg = e.what();
            if (const auto *d = dynamic_cast<const ExceptionBase *>(&e))
              {
                std::ostringstream os;
                d->print_info(os);
                msg = os.str();
              }
            throw InputError("Mesh: GridGenerator '" + params.grid_generator
                             + "' with arguments '" + params.grid_arguments
                             + "' failed: " + msg);
          }
      }
    tria.refine_global(params.global_refinements);

    for (const auto &box : params.local_refinement_boxes)
      {
        if (box.lower.size() != dim)
          throw InputError("Mesh/Local refinement boxes: a box of dimension "
                           + std::to_string(box.lower.size())
                           + " in a dim = " + std::to_string(dim) + " mesh");
        for (unsigned int level = 0; level < box.levels; ++level)
          {
            for (const auto &cell : tria.active_cell_iterators())
              if (cell->is_locally_owned())
                {
                  const Point<dim> c      = cell->center();
                  bool             inside = true;
                  for (unsigned int d = 0; d < dim; ++d)
                    inside
                      = inside && c[d] >= box.lower[d] && c[d] <= box.upper[d];
                  if (inside)
                    cell->set_refine_flag();
                }
            tria.execute_coarsening_and_refinement();
          }
      }
  }

  template void
  create_mesh(Triangulation<2> &, const MeshParameters &);
  template void
  create_mesh(Triangulation<3> &, const MeshParameters &);
} // namespace ifem
