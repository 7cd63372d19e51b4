// Shared by the coupling tests: the fluid setups the transfer must work on
// (a p4est mesh, uniform / graded / adaptively refined, the fluid's
// FESystem(Q1^dim, Q1) or a plain FESystem(Q1^dim), hanging-node and
// Dirichlet constraints), random points, point loads and fluid fields, the
// reproduction error of a transfer, and the message of an InputError.
#ifndef ifem_tests_coupling_common_h
#define ifem_tests_coupling_common_h

#include <ifem/base/exceptions.h>
#include <ifem/coupling/transfer.h>

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace coupling_tests
{
  using namespace dealii;

  enum class MeshKind
  {
    uniform,
    graded,
    adaptive
  };

  inline std::string
  mesh_name(const MeshKind k)
  {
    return k == MeshKind::uniform  ? "uniform"
           : k == MeshKind::graded ? "graded"
                                   : "adaptive";
  }

  const std::vector<MeshKind> all_meshes
    = {MeshKind::uniform, MeshKind::graded, MeshKind::adaptive};

  /**
   * The unit cube with 2^level cells per direction: uniform; graded
   * (4 coarse cells per direction of sizes growing by 1.7, then level-2
   * global refinements); or adaptive (level-1 global refinements, then the
   * cells within 0.3 of (0.35,..) refined once more: hanging nodes).
   */
  template <int dim>
  void
  make_mesh(Triangulation<dim> &tria,
            const MeshKind      kind,
            const unsigned int  level)
  {
    if (kind == MeshKind::graded)
      {
        std::vector<double> sizes = {1., 1.7, 1.7 * 1.7, 1.7 * 1.7 * 1.7};
        double              total = 0;
        for (double s : sizes)
          total += s;
        for (double &s : sizes)
          s /= total;
        std::vector<std::vector<double>> steps(dim, sizes);
        // the grading runs the other way in y, so no corner is special
        std::reverse(steps[1].begin(), steps[1].end());
        Point<dim> lo, hi;
        for (unsigned int d = 0; d < dim; ++d)
          hi[d] = 1.;
        GridGenerator::subdivided_hyper_rectangle(tria, steps, lo, hi, true);
        tria.refine_global(level - 2);
      }
    else
      {
        GridGenerator::hyper_cube(tria, 0., 1., true);
        tria.refine_global(kind == MeshKind::uniform ? level : level - 1);
        if (kind == MeshKind::adaptive)
          {
            Point<dim> c;
            for (unsigned int d = 0; d < dim; ++d)
              c[d] = 0.35;
            for (const auto &cell : tria.active_cell_iterators())
              if (cell->is_locally_owned() && cell->center().distance(c) < 0.3)
                cell->set_refine_flag();
            tria.execute_coarsening_and_refinement();
          }
      }
  }

  /** A fluid setup: mesh, DoFs, constraints, vectors. */
  template <int dim>
  struct Fluid
  {
    Fluid(const MeshKind     kind,
          const unsigned int level,
          const bool         with_pressure  = true,
          const bool         with_dirichlet = false,
          const MPI_Comm     comm           = MPI_COMM_WORLD)
        : comm(comm)
        , tria(comm)
        , fe(with_pressure ? FESystem<dim>(FESystem<dim>(FE_Q<dim>(1), dim),
                                           1,
                                           FE_Q<dim>(1),
                                           1)
                           : FESystem<dim>(FE_Q<dim>(1), dim))
        , dof_handler(tria)
    {
      make_mesh(tria, kind, level);
      dof_handler.distribute_dofs(fe);
      DoFRenumbering::component_wise(dof_handler);
      owned    = dof_handler.locally_owned_dofs();
      relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
      constraints.reinit(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      if (with_dirichlet)
        {
          // no-slip on the walls x = 0 and y = 1 (boundary ids 0 and 3)
          std::vector<bool> mask(fe.n_components(), false);
          for (unsigned int d = 0; d < dim; ++d)
            mask[d] = true;
          for (types::boundary_id b : {0, 3})
            VectorTools::interpolate_boundary_values(
              dof_handler,
              b,
              Functions::ZeroFunction<dim>(fe.n_components()),
              constraints,
              ComponentMask(mask));
        }
      constraints.close();
    }

    /** The ghosted fluid vector of the velocity field @p f (dim components). */
    TrilinosWrappers::MPI::Vector
    field(const std::function<Tensor<1, dim>(const Point<dim> &)> &f) const
    {
      class F : public Function<dim>
      {
      public:
        F(const std::function<Tensor<1, dim>(const Point<dim> &)> &f,
          unsigned int                                             n)
            : Function<dim>(n)
            , f(f)
        {}
        double
        value(const Point<dim> &p, const unsigned int c) const override
        {
          return c < dim ? f(p)[c] : 0.;
        }
        std::function<Tensor<1, dim>(const Point<dim> &)> f;
      };
      TrilinosWrappers::MPI::Vector v(owned, comm);
      VectorTools::interpolate(dof_handler, F(f, fe.n_components()), v);
      constraints.distribute(v);
      TrilinosWrappers::MPI::Vector ghosted(owned, relevant, comm);
      ghosted = v;
      return ghosted;
    }

    TrilinosWrappers::MPI::Vector
    zero_vector() const
    {
      return TrilinosWrappers::MPI::Vector(owned, comm);
    }

    /** After a change of the mesh: new DoFs, no constraints (closed). */
    void
    reset_dofs()
    {
      dof_handler.distribute_dofs(fe);
      owned    = dof_handler.locally_owned_dofs();
      relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
      constraints.clear();
      constraints.reinit(relevant);
      constraints.close();
    }

    /** The DoFs of velocity component @p c. */
    IndexSet
    velocity_dofs(const unsigned int c) const
    {
      std::vector<bool> mask(fe.n_components(), false);
      mask[c] = true;
      return DoFTools::extract_dofs(dof_handler, ComponentMask(mask));
    }

    MPI_Comm                                  comm;
    parallel::distributed::Triangulation<dim> tria;
    FESystem<dim>                             fe;
    DoFHandler<dim>                           dof_handler;
    IndexSet                                  owned, relevant;
    AffineConstraints<double>                 constraints;
  };

  /**
   * @p n random points in the unit cube (the same on every rank), and,
   * if @p near_boundary, as many again within 1e-3 h of a face, on a face,
   * on an edge or at a corner.
   */
  template <int dim>
  std::vector<Point<dim>>
  random_points(const unsigned int n,
                const bool         near_boundary,
                const unsigned int seed = 42)
  {
    std::mt19937                           gen(seed);
    std::uniform_real_distribution<double> u(0., 1.);
    std::vector<Point<dim>>                p;
    for (unsigned int i = 0; i < n; ++i)
      {
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = u(gen);
        p.push_back(x);
      }
    if (near_boundary)
      for (unsigned int i = 0; i < n; ++i)
        {
          Point<dim> x;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = u(gen);
          // pull 1, 2 or all coordinates onto / next to a face
          const unsigned int k = 1 + i % dim;
          for (unsigned int d = 0; d < k; ++d)
            {
              const unsigned int dd   = (i + d) % dim;
              const double       side = (i / dim) % 2 == 0 ? 0. : 1.;
              const double       gap  = (i % 3 == 0 ? 0. : 1e-6 * u(gen));
              x[dd]                   = side == 0. ? gap : 1. - gap;
            }
          p.push_back(x);
        }
    return p;
  }

  /**
   * Random point forces (components in [-1, 1)) and masses (in [0, 2)),
   * drawn from @p gen in the order force, mass of point 0, of point 1, ...
   */
  template <int dim>
  void
  random_loads(std::mt19937                &gen,
               const unsigned int           n,
               std::vector<Tensor<1, dim>> &forces,
               std::vector<double>         &masses)
  {
    std::uniform_real_distribution<double> u(-1., 1.);
    forces.resize(n);
    masses.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        for (unsigned int d = 0; d < dim; ++d)
          forces[i][d] = u(gen);
        masses[i] = 1. + u(gen);
      }
  }

  /**
   * max |sum phi - 1| and max |sum phi (x_J - x)| over the points of
   * @p transfer (the weights of this rank).
   */
  template <int dim>
  std::pair<double, double>
  reproduction_error(const ifem::coupling::Transfer<dim> &transfer)
  {
    double e0 = 0, e1 = 0;
    for (unsigned int i = 0; i < transfer.n_points(); ++i)
      {
        double         sum = 0;
        Tensor<1, dim> first;
        for (const auto &w : transfer.local_weights(i))
          {
            sum += w.second;
            first += w.second * (w.first - transfer.get_points()[i]);
          }
        e0 = std::max(e0, std::abs(sum - 1.));
        e1 = std::max(e1, first.norm());
      }
    return {e0, e1};
  }

  /** The message of the InputError that @p f throws; empty if none. */
  template <typename F>
  std::string
  error_of(const F &f)
  {
    try
      {
        f();
      }
    catch (const ifem::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace coupling_tests

#endif
