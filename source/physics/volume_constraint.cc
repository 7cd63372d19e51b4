// The volume penalty on hollow cells: k (V - V0)^2 / (2 V0) per solid, its
// force a uniform pressure on the cavity's faces.

#include <ifem/base/exceptions.h>
#include <ifem/physics/volume_constraint.h>
#include <ifem/solid/solid.h>

#include <algorithm>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      const std::string section = "Interactions/volume/";
    }

    template <int dim>
    void
    VolumeConstraint<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Solids",
                        "all",
                        Patterns::Anything(),
                        "The solids (names of FSI/Solids, comma-separated) "
                        "whose enclosed volume is held, or all; each needs "
                        "Solid/Enclosed volume boundaries.");
      prm.declare_entry("Stiffness",
                        "",
                        Patterns::Anything(),
                        "k of k (V - V0)^2 / (2 V0), a pressure: the "
                        "cavity's pressure k (V0 - V) / V0.");
    }

    template <int dim>
    VolumeConstraint<dim>::VolumeConstraint(
      ParameterHandler               &prm,
      const std::vector<std::string> &solid_names)
    {
      solids
        = parse_solid_list(prm.get("Solids"), solid_names, section + "Solids");
      const std::string text = Utilities::trim(prm.get("Stiffness"));
      try
        {
          stiffness = Utilities::string_to_double(text);
        }
      catch (...)
        {
          throw InputError(section + "Stiffness = '" + text
                           + "': must be set to a number");
        }
      if (!(stiffness > 0))
        throw InputError(section + "Stiffness = " + text
                         + ": must be positive");
    }

    template <int dim>
    double
    VolumeConstraint<dim>::add_nodal_forces(
      const std::vector<SolidView<dim>>        &views,
      const double                              time,
      std::vector<std::vector<Tensor<1, dim>>> &forces) const
    {
      (void)time;
      double energy = 0;
      for (const unsigned int s : solids)
        {
          const solid::Solid<dim> *solid = views[s].solid;
          if (solid == nullptr
              || solid->get_parameters().enclosed_volume_boundaries.empty())
            throw InputError(section + "Solids: '" + views[s].name
                             + "' has no Solid/Enclosed volume boundaries");
          const double V0 = solid->enclosed_volume(false);
          const double dV = solid->enclosed_volume() - V0;
          energy += stiffness * dV * dV / (2 * V0);
          if (this->volume_force_implicit)
            continue;
          const auto   gradient = solid->enclosed_volume_gradient();
          const double factor   = -stiffness * dV / V0;
          for (unsigned int a = 0; a < gradient.size(); ++a)
            forces[s][a] += factor * gradient[a];
        }
      return energy;
    }

    template <int dim>
    double
    VolumeConstraint<dim>::enclosed_volume_stiffness(const unsigned int s) const
    {
      return std::find(solids.begin(), solids.end(), s) != solids.end()
               ? stiffness
               : 0.;
    }

    template class VolumeConstraint<2>;
    template class VolumeConstraint<3>;

    IFEM_REGISTER_FORCE_TERM("volume",
                             "a penalty on the change of the volume a hollow "
                             "solid encloses",
                             VolumeConstraint)
  } // namespace physics
} // namespace ifem
