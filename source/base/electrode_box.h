// The `electrode_box` grid generator of create_mesh() (mesh.cc).
#ifndef ifem_base_electrode_box_h
#define ifem_base_electrode_box_h

#include <deal.II/grid/tria.h>

#include <string>

namespace ifem
{
  /**
   * A subdivided box whose boundary carries electrode patches:
   * `Grid arguments = lower : upper : subdivisions ; patch ; patch ...`,
   * e.g. `0,0,0 : 4,2,1 : 16,8,4 ; 6 : 0,0,0 : 1.8,2,0 ; 7 : 2.2,0,0 :
   * 4,2,0`. The box is GridGenerator::subdivided_hyper_rectangle with
   * colorized sides (ids 0 ... 2 dim - 1: x = lower, x = upper, y = lower,
   * ...). A patch `id : lo : hi [: centre : R]` gives the boundary id
   * `id` to every boundary face of the coarse box whose centre lies in the
   * closed box [lo, hi] and, if a centre and a radius are given, within
   * the distance R of the centre (a half-disc is a ball cut by the box).
   * Later patches override earlier ones. The patches are set on the
   * coarse mesh, whose faces the refined ones inherit (the parallel
   * fluid mesh is refined after the boundary ids are set), so the
   * subdivisions set how finely a curved pad is resolved.
   *
   * InputError naming `Mesh/Grid arguments` and the part at fault: a box
   * that is not three `:` parts of dim numbers, upper <= lower, a
   * subdivision < 1, a patch that is not 3 or 5 parts, an id above 254
   * or one of the sides', a patch that holds no boundary face.
   */
  template <int dim>
  void
  electrode_box_from_arguments(dealii::Triangulation<dim> &tria,
                               const std::string          &arguments);
} // namespace ifem

#endif
