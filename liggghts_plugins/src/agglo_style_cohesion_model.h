/* The project's cohesion models, in the format of LIGGGHTS' generated
 * style_cohesion_model.h (include with COHESION_MODEL defined to list them).
 * Ids 48-63 are reserved for this project (6-bit slot, stock uses 0-8). */
#include "cohesion_model_richefeu_capillary_viscous.h"
#include "cohesion_model_hamaker.h"
#include "cohesion_model_constant_capillary.h"
