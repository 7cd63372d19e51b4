/**
 * @file
 * Meshes from the .prm: a deal.II GridGenerator function by name and
 * arguments, or a gmsh .msh file; then global and local refinement.
 */
#ifndef ifem_base_mesh_h
#define ifem_base_mesh_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  /**
   * The entries of a `Mesh` subsection:
   * - `Grid generator`: a GridGenerator function name (as
   *   GridGenerator::generate_from_name_and_arguments() knows them, e.g.
   *   `hyper_rectangle`, `subdivided_hyper_rectangle`, `channel_with_cylinder`)
   *   or `file` to read `Mesh file`;
   * - `Grid arguments`: its arguments, `;`-separated (deal.II's syntax);
   * - `Mesh file`: a gmsh .msh file (relative paths are relative to the
   *   .prm's folder if not found from the working directory);
   * - `Global refinements`;
   * - `Local refinement boxes`: `x0,y0[,z0] : x1,y1[,z1] : n` items,
   *   `;`-separated: cells whose centre lies in the box are refined n more
   *   times.
   * - `Colorize boundaries`: for hyper_rectangle-like generators whose
   *   arguments include a colorize flag, this is already part of the
   *   arguments; listed here for the meshes read from files it has no
   *   effect.
   */
  struct MeshParameters
  {
    std::string  grid_generator = "hyper_cube";
    std::string  grid_arguments = "0 : 1 : true";
    std::string  mesh_file;
    unsigned int global_refinements = 0;

    struct Box
    {
      std::vector<double> lower, upper;
      unsigned int        levels;
    };
    std::vector<Box> local_refinement_boxes;

    static void
    declare_parameters(ParameterHandler  &prm,
                       const std::string &default_generator = "hyper_cube",
                       const std::string &default_arguments = "0 : 1 : true",
                       const unsigned int default_refinements = 0);

    /**
     * Reads the entries; throws InputError if the mesh file is named but
     * does not exist, or a box is malformed. @p base_directory is tried
     * for relative file names.
     */
    void
    parse_parameters(ParameterHandler  &prm,
                     const std::string &base_directory = "");
  };

  /**
   * Creates the coarse mesh of @p params in @p tria and refines it. Throws
   * InputError naming the generator and arguments if deal.II rejects them.
   */
  template <int dim>
  void
  create_mesh(Triangulation<dim> &tria, const MeshParameters &params);

  /** The folder of @p filename ("" if it has none), with a trailing '/'. */
  std::string
  directory_of(const std::string &filename);
} // namespace ifem

#endif
