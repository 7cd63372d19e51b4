/**
 * @file
 * The discrete delta functions as strategies: the interface Kernel<dim>,
 * the common base of the window kernels, and the registry that creates a
 * kernel by the name `Coupling/Kernel` gives. A new kernel is one class
 * derived from Kernel (or WindowKernel) and one
 * IFEM_REGISTER_COUPLING_KERNEL in its .cc file.
 */
#ifndef ifem_coupling_kernel_h
#define ifem_coupling_kernel_h

#include <ifem/coupling/fluid_nodes.h>
#include <ifem/coupling/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ifem
{
  namespace coupling
  {
    using namespace dealii;

    /** What a kernel reads when it computes the weights of the points. */
    template <int dim>
    struct KernelData
    {
      /** The fluid nodes this rank knows. */
      const FluidNodes<dim> &nodes;
      /** The points, the same on every rank. */
      const std::vector<Point<dim>> &points;
      /**
       * N_J(x_I), the Q1 shape functions of the locally owned cell that
       * holds point I, on the rank that owns the point (Transfer::
       * point_owner()); an empty row on the other ranks.
       */
      const WeightRows<double> &cell_values;
      /** The fluid triangulation's communicator. */
      MPI_Comm communicator;
    };

    /**
     * A discrete delta function: the weights phi_J(x_I) of the fluid nodes
     * J for each point x_I. Interpolation is v_I = sum_J phi_J(x_I) v_J and
     * spreading its transpose, so a kernel only defines the weights.
     */
    template <int dim>
    class Kernel
    {
    public:
      virtual ~Kernel() = default;

      /** The name under which the kernel is registered. */
      virtual std::string
      name() const = 0;

      /**
       * Node J sees the points x with |x_d - x_Jd| <= r h_Jd, r the value
       * returned; Transfer then gives FluidNodes the support boxes of the
       * owned nodes. Zero: the kernel reads only the nodes of the cell that
       * holds a point, and no boxes are built.
       */
      virtual double
      support_radius() const = 0;

      /**
       * One row of (node, phi_J(x_I)) pairs per point, for the nodes whose
       * contribution this rank computes; interpolation sums the rows over
       * all ranks. Collective on @p data.communicator. A point whose weights
       * cannot be formed is an InputError naming its index and coordinates,
       * thrown on every rank.
       */
      virtual void
      compute_weights(const KernelData<dim> &data,
                      WeightRows<double>    &weights) const = 0;
    };

    /**
     * A kernel that is a tensor product window on the owned nodes whose
     * support holds the point: with y = x_J - x and a_Jd = dilation() h_Jd,
     * phi_J(x) = dV_J prod_d window(y_d / a_Jd) / a_Jd, support |z| < 2.
     * A derived class may then correct the rows (correct()).
     */
    template <int dim>
    class WindowKernel : public Kernel<dim>
    {
    public:
      /** a = dilation() h. */
      virtual double
      dilation() const = 0;

      /** The one-dimensional window w(z), zero for |z| >= 2. */
      virtual double
      window(const double z) const = 0;

      /** 2 dilation(). */
      double
      support_radius() const override;

      /** The window of each node whose support box holds the point. */
      void
      compute_weights(const KernelData<dim> &data,
                      WeightRows<double>    &weights) const override;

    protected:
      /**
       * Changes the window values of @p weights; called after every rank
       * has its rows. Leaves them as they are by default.
       */
      virtual void
      correct(const KernelData<dim> &data, WeightRows<double> &weights) const;
    };

    /**
     * The kernels `Coupling/Kernel` can name, in the style of ASPECT's
     * plugins: each registers itself with IFEM_REGISTER_COUPLING_KERNEL.
     */
    struct KernelRegistry
    {
      struct Entry
      {
        std::string name;
        /** One line for the description of `Coupling/Kernel`. */
        std::string description;
        std::function<std::unique_ptr<Kernel<2>>(const TransferParameters &)>
          create_2d;
        std::function<std::unique_ptr<Kernel<3>>(const TransferParameters &)>
          create_3d;
      };

      /** Adds @p entry; returns true (for the static registration). */
      static bool
      add(Entry entry);

      /**
       * The entry called @p name; InputError naming `Coupling/Kernel` and
       * the known names otherwise.
       */
      static const Entry &
      get(const std::string &name);

      /** The registered names in alphabetical order, joined by @p separator. */
      static std::string
      names(const std::string &separator = "|");

      /** "name (description), ..." of every registered kernel. */
      static std::string
      descriptions();
    };

    /**
     * The kernel `parameters.kernel` of the registry, made from
     * @p parameters (InputError naming `Coupling/Kernel` if unknown).
     */
    template <int dim>
    std::unique_ptr<Kernel<dim>>
    create_kernel(const TransferParameters &parameters);
  } // namespace coupling
} // namespace ifem

/**
 * Registers the class template CLASS<dim>, derived from
 * ifem::coupling::Kernel<dim> and constructible from a
 * `const ifem::coupling::TransferParameters &`, under NAME.
 */
#define IFEM_REGISTER_COUPLING_KERNEL(NAME, DESCRIPTION, CLASS) \
  namespace                                                     \
  {                                                             \
    const bool ifem_registered_kernel_##CLASS                   \
      = ::ifem::coupling::KernelRegistry::add(                  \
        {NAME,                                                  \
         DESCRIPTION,                                           \
         [](const ::ifem::coupling::TransferParameters &p)      \
           -> std::unique_ptr<::ifem::coupling::Kernel<2>> {    \
           return std::make_unique<CLASS<2>>(p);                \
         },                                                     \
         [](const ::ifem::coupling::TransferParameters &p)      \
           -> std::unique_ptr<::ifem::coupling::Kernel<3>> {    \
           return std::make_unique<CLASS<3>>(p);                \
         }});                                                   \
  }

#endif
