// The force-term registry and `subsection Interactions`.

#include <ifem/base/exceptions.h>
#include <ifem/physics/interaction_term.h>

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace ifem
{
  namespace physics
  {
    namespace
    {
      std::vector<std::string>
      split_names(const std::string &list)
      {
        std::vector<std::string> names;
        for (const auto &n : Utilities::split_string_list(list, ','))
          if (!n.empty())
            names.push_back(n);
        return names;
      }

      void
      declare_terms_entry(ParameterHandler &prm)
      {
        prm.enter_subsection("Interactions");
        prm.declare_entry("Terms",
                          "",
                          Patterns::Anything(),
                          "Comma-separated names of force terms between "
                          "the solids ("
                            + ForceTermRegistry::names()
                            + "); each has a subsection of that name here "
                              "with its entries (doc/physics.md).");
        prm.leave_subsection();
      }

      InputError
      unknown_term(const std::string &name)
      {
        return InputError("Interactions/Terms: '" + name
                          + "' is not a known force term (known: "
                          + ForceTermRegistry::names() + ")");
      }
    } // namespace

    std::vector<ForceTermRegistry::Entry> &
    ForceTermRegistry::entries()
    {
      static std::vector<Entry> list;
      return list;
    }

    const ForceTermRegistry::Entry *
    ForceTermRegistry::find(const std::string &name)
    {
      for (const auto &e : entries())
        if (e.name == name)
          return &e;
      return nullptr;
    }

    std::string
    ForceTermRegistry::names()
    {
      std::vector<std::string> n;
      for (const auto &e : entries())
        n.push_back(e.name);
      std::sort(n.begin(), n.end());
      std::string s;
      for (const auto &name : n)
        s += (s.empty() ? "" : ", ") + name;
      return s;
    }

    bool
    ForceTermRegistry::add(Entry entry)
    {
      entries().push_back(std::move(entry));
      return true;
    }

    void
    InteractionParameters::declare_parameters(ParameterHandler  &prm,
                                              const std::string &prm_text)
    {
      declare_terms_entry(prm);
      // a first, lenient pass over the text for the listed names
      ParameterHandler peek;
      declare_terms_entry(peek);
      try
        {
          peek.parse_input_from_string(prm_text, "", true);
        }
      catch (...)
        {
          // a syntax error is reported by the strict second pass
        }
      peek.enter_subsection("Interactions");
      const auto names = split_names(peek.get("Terms"));
      peek.leave_subsection();
      prm.enter_subsection("Interactions");
      for (const auto &name : names)
        {
          const ForceTermRegistry::Entry *e = ForceTermRegistry::find(name);
          if (e == nullptr)
            throw unknown_term(name);
          prm.enter_subsection(name);
          e->declare_parameters(prm);
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }

    void
    InteractionParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Interactions");
      terms = split_names(prm.get("Terms"));
      prm.leave_subsection();
      for (unsigned int i = 0; i < terms.size(); ++i)
        {
          if (ForceTermRegistry::find(terms[i]) == nullptr)
            throw unknown_term(terms[i]);
          for (unsigned int j = 0; j < i; ++j)
            if (terms[i] == terms[j])
              throw InputError("Interactions/Terms: '" + terms[i]
                               + "' is named twice");
        }
    }

    template <int dim>
    std::vector<std::unique_ptr<InteractionTerm<dim>>>
    InteractionParameters::create_terms(
      ParameterHandler               &prm,
      const std::vector<std::string> &solid_names) const
    {
      std::vector<std::unique_ptr<InteractionTerm<dim>>> created;
      for (const auto &name : terms)
        {
          const ForceTermRegistry::Entry *e = ForceTermRegistry::find(name);
          if (e == nullptr)
            throw unknown_term(name);
          const InputError undeclared(
            "Interactions/Terms: the subsection '" + name
            + "' was not declared (a --set of Interactions/Terms cannot add "
              "terms; name them in the file)");
          prm.enter_subsection("Interactions");
          try
            {
              prm.enter_subsection(name);
            }
          catch (...)
            {
              prm.leave_subsection();
              throw undeclared;
            }
          try
            {
              if constexpr (dim == 2)
                created.push_back(e->create_2d(prm, solid_names));
              else
                created.push_back(e->create_3d(prm, solid_names));
            }
          catch (const InputError &)
            {
              prm.leave_subsection();
              prm.leave_subsection();
              throw;
            }
          catch (const std::exception &)
            {
              // an entry the term reads is not declared
              prm.leave_subsection();
              prm.leave_subsection();
              throw undeclared;
            }
          prm.leave_subsection();
          prm.leave_subsection();
        }
      return created;
    }

    template std::vector<std::unique_ptr<InteractionTerm<2>>>
    InteractionParameters::create_terms<2>(
      ParameterHandler &,
      const std::vector<std::string> &) const;
    template std::vector<std::unique_ptr<InteractionTerm<3>>>
    InteractionParameters::create_terms<3>(
      ParameterHandler &,
      const std::vector<std::string> &) const;
  } // namespace physics
} // namespace ifem
