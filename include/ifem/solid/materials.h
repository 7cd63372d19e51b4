/**
 * @file
 * Hyperelastic material laws of the total-Lagrangian solid: the strain
 * energy W(C), the second Piola-Kirchhoff stress S = dW/dE = 2 dW/dC and
 * the consistent tangent dS/dE, behind one interface chosen by name.
 *
 * In 2d the laws are those of plane strain: C is the in-plane 2x2 block of
 * the 3d right Cauchy-Green tensor, whose out-of-plane entry is C_33 = 1.
 * The invariants are the 3d ones (I1 = tr C + 1, ...), so a 2d run is the
 * 3d material in plane strain, not a "2d material".
 */
#ifndef ifem_solid_materials_h
#define ifem_solid_materials_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>

#include <memory>
#include <string>

namespace ifem
{
  namespace solid
  {
    using namespace dealii;

    /** S and dS/dE at one point. */
    template <int dim>
    struct StressAndTangent
    {
      SymmetricTensor<2, dim> S;
      SymmetricTensor<4, dim> tangent;
    };

    /**
     * A hyperelastic law W(C). Implementations are stateless, so one object
     * serves all quadrature points.
     */
    template <int dim>
    class Material
    {
    public:
      virtual ~Material() = default;

      /** The strain energy per unit reference volume. */
      virtual double
      energy(const SymmetricTensor<2, dim> &C) const = 0;

      /** S = 2 dW/dC. */
      virtual SymmetricTensor<2, dim>
      stress(const SymmetricTensor<2, dim> &C) const = 0;

      /** S and the consistent tangent dS/dE = 4 d^2W/dC^2. */
      virtual StressAndTangent<dim>
      stress_and_tangent(const SymmetricTensor<2, dim> &C) const = 0;

      /** The material's name as the .prm knows it. */
      virtual std::string
      name() const = 0;
    };

    /**
     * The parameters of all materials: the `Material` entry of the calling
     * subsection names the law, the moduli follow.
     */
    struct MaterialParameters
    {
      /**
       * `St Venant-Kirchhoff`, `neo-Hookean` (compressible),
       * `Mooney-Rivlin` or `nearly incompressible neo-Hookean`.
       */
      std::string name          = "neo-Hookean";
      double      shear_modulus = 1.;
      double      poisson_ratio = 0.3;
      /** Bulk modulus of the split laws; 0: from mu and nu. */
      double bulk_modulus = 0.;
      /** Mooney-Rivlin: c1 + c2 = mu / 2; c2 = fraction * mu / 2. */
      double mooney_rivlin_c2_fraction = 0.3;

      /** Declares the entries in the current subsection. */
      static void
      declare_parameters(ParameterHandler &prm);

      /** Reads and checks them; InputError names the entry at fault. */
      void
      parse_parameters(ParameterHandler &prm, const std::string &section);

      /** lambda = 2 mu nu / (1 - 2 nu) */
      double
      lambda() const;

      /** The bulk modulus used by the split laws. */
      double
      kappa() const;
    };

    /** "St Venant-Kirchhoff|neo-Hookean|..." for a Patterns::Selection. */
    std::string
    material_names();

    /** The material @p params names. */
    template <int dim>
    std::unique_ptr<Material<dim>>
    create_material(const MaterialParameters &params);
  } // namespace solid
} // namespace ifem

#endif
