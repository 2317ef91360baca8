/* The project's normal models, in the format of LIGGGHTS' generated
 * style_normal_model.h (include with NORMAL_MODEL defined to list them).
 * Ids 48-63 are reserved for this project (6-bit slot, stock uses 0-12). */
#include "normal_model_softcore.h"
