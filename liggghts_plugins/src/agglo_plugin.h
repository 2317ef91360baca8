/* agglo LIGGGHTS plugin: public entry points (the only exported symbols). */
#ifndef AGGLO_PLUGIN_H
#define AGGLO_PLUGIN_H

#define AGGLO_API __attribute__((visibility("default")))

namespace LAMMPS_NS {
class LAMMPS;
class Modify;
}  // namespace LAMMPS_NS

extern "C" {
/* Registers the project's contact models with the contact-model, pair-style
 * and wall-style factories of libliggghts (process-wide singletons).
 * Idempotent; called by agglo_install(). */
AGGLO_API void agglo_register_contact_styles();

/* Everything a LAMMPS instance needs: contact styles (once), the project's
 * fixes and computes in this Modify's style tables, and the triclinic
 * prd_lamda repair of the Domain.  Runs after every Modify constructor
 * (also after `clear`), see upstream/agglo_interpose.cpp. */
AGGLO_API void agglo_install(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Modify *modify);

/* Writes the project's styles (one per line, "kind name") to the stream. */
AGGLO_API void agglo_print_styles(void *file);
/* The triclinic lamda box that upstream LIGGGHTS 3.8 leaves at 0
 * (upstream/agglo_triclinic_lamda.cpp); called by agglo_install(). */
void agglo_repair_triclinic_lamda(LAMMPS_NS::LAMMPS *lmp);

/* Version string of the plugin. */
AGGLO_API const char *agglo_version();
}

#endif
