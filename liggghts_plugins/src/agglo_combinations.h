/* The contact-model combinations registered for each of the project's
 * cohesion models: THE one list.  Every pair style and wall style
 * `gran model N tangential T cohesion C rolling_friction R surface S` with N,
 * T, R, S from these lists and C one of agglo_style_cohesion_model.h is
 * compiled into the plugin; any other combination naming one of our cohesion
 * models fails with a message listing these. */
#ifndef AGGLO_COMBINATIONS_H
#define AGGLO_COMBINATIONS_H

#include "contact_models.h"
#include "agglo_style_cohesion_model.h"
#include "agglo_style_normal_model.h"

namespace agglo {

template <int... Ids>
struct IntList {};

using namespace LIGGGHTS::ContactModels;

typedef IntList<HOOKE, HOOKE_STIFFNESS, HERTZ, HERTZ_STIFFNESS, SOFTCORE> NormalModels;
typedef IntList<TANGENTIAL_NO_HISTORY, TANGENTIAL_HISTORY> TangentialModels;
typedef IntList<ROLLING_OFF, ROLLING_EPSD2> RollingModels;
typedef IntList<SURFACE_DEFAULT> SurfaceModels;

// the cohesion models themselves: agglo_style_cohesion_model.h; the
// project's normal models (agglo_style_normal_model.h) are also registered
// with cohesion off, over the tangential x rolling x surface lists

static const int FIRST_AGGLO_COHESION_ID = 48;
static const int LAST_AGGLO_COHESION_ID = 63;
static const int FIRST_AGGLO_NORMAL_ID = 48;

}  // namespace agglo

#endif
