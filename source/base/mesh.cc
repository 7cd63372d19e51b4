#include <ifem/base/exceptions.h>
#include <ifem/base/mesh.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>

#include <fstream>
#include <sstream>

namespace ifem
{
  std::string
  directory_of(const std::string &filename)
  {
    const auto slash = filename.rfind('/');
    return slash == std::string::npos ? std::string() :
                                        filename.substr(0, slash + 1);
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
                      "A deal.II GridGenerator function name, or 'file' "
                      "to read the gmsh file of 'Mesh file'.");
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
        if (!std::ifstream(mesh_file) && mesh_file[0] != '/' &&
            std::ifstream(base_directory + mesh_file))
          mesh_file = base_directory + mesh_file;
        if (!std::ifstream(mesh_file))
          throw InputError("Mesh file '" + mesh_file +
                           "' does not exist or cannot be read");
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
            throw InputError("Mesh/Local refinement boxes: cannot read '" +
                             item + "' (expected 'x0,y0 : x1,y1 : n')");
          }
      }
  }

  template <int dim>
  void
  create_mesh(Triangulation<dim> &tria, const MeshParameters &params)
  {
    if (params.grid_generator == "file")
      {
        GridIn<dim> grid_in(tria);
        try
          {
            grid_in.read(params.mesh_file);
          }
        catch (const std::exception &e)
          {
            throw InputError("cannot read the mesh file '" + params.mesh_file +
                             "': " + e.what());
          }
      }
    else
      {
        try
          {
            GridGenerator::generate_from_name_and_arguments(
              tria, params.grid_generator, params.grid_arguments);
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
            throw InputError("Mesh: GridGenerator '" + params.grid_generator +
                             "' with arguments '" + params.grid_arguments +
                             "' failed: " + msg);
          }
      }
    tria.refine_global(params.global_refinements);

    for (const auto &box : params.local_refinement_boxes)
      {
        if (box.lower.size() != dim)
          throw InputError("Mesh/Local refinement boxes: a box of dimension " +
                           std::to_string(box.lower.size()) +
                           " in a dim = " + std::to_string(dim) + " mesh");
        for (unsigned int level = 0; level < box.levels; ++level)
          {
            for (const auto &cell : tria.active_cell_iterators())
              if (cell->is_locally_owned())
                {
                  const Point<dim> c      = cell->center();
                  bool             inside = true;
                  for (unsigned int d = 0; d < dim; ++d)
                    inside = inside && c[d] >= box.lower[d] &&
                             c[d] <= box.upper[d];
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
