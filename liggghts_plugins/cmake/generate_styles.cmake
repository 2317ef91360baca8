# Regenerates the style_*.h headers that Debian's libliggghts-dev does not ship.
#
# Same rule as upstream LIGGGHTS src/Make.sh: style_<name>.h includes every
# installed header <prefix>*.h that mentions <TAG>.  The headers must describe
# exactly what libliggghts.so was built with, so the project's own models are
# never added here (they are registered at run time, see agglo_register.cpp).
#
# Invoked as: cmake -DLIGGGHTS_INCLUDE_DIR=... -DOUT_DIR=... -P generate_styles.cmake
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT OUT_DIR)
  message(FATAL_ERROR "generate_styles.cmake needs LIGGGHTS_INCLUDE_DIR and OUT_DIR")
endif()

# TAG|prefix|name  (prefix "-" means: every header, as Make.sh's "" prefix)
set(AGGLO_STYLE_TABLE
  "ANGLE_CLASS|angle_|angle"
  "ATOM_CLASS|atom_vec_|atom"
  "BODY_CLASS|body_|body"
  "BOND_CLASS|bond_|bond"
  "COMMAND_CLASS|-|command"
  "COMPUTE_CLASS|compute_|compute"
  "DIHEDRAL_CLASS|dihedral_|dihedral"
  "DUMP_CLASS|dump_|dump"
  "FIX_CLASS|fix_|fix"
  "IMPROPER_CLASS|improper_|improper"
  "INTEGRATE_CLASS|-|integrate"
  "KSPACE_CLASS|-|kspace"
  "MINIMIZE_CLASS|min_|minimize"
  "PAIR_CLASS|pair_|pair"
  "READER_CLASS|reader_|reader"
  "REGION_CLASS|region_|region"
  "MESHMODULE_CLASS|mesh_module_|mesh_module"
  "MESHMOVER_CLASS|mesh_mover_|mesh_mover"
  "CFD_DATACOUPLING_CLASS|cfd_datacoupling_|cfd_datacoupling"
  "CFD_REGIONMODEL_CLASS|cfd_regionmodel_|cfd_regionmodel"
  "SPH_KERNEL_CLASS|sph_kernel_|sph_kernel"
  "SURFACE_MODEL|surface_model_|surface_model"
  "NORMAL_MODEL|normal_model_|normal_model"
  "TANGENTIAL_MODEL|tangential_model_|tangential_model"
  "COHESION_MODEL|cohesion_model_|cohesion_model"
  "ROLLING_MODEL|rolling_model_|rolling_model"
)

file(MAKE_DIRECTORY "${OUT_DIR}")
foreach(entry IN LISTS AGGLO_STYLE_TABLE)
  string(REPLACE "|" ";" _parts "${entry}")
  list(GET _parts 0 tag)
  list(GET _parts 1 prefix)
  list(GET _parts 2 name)
  if(prefix STREQUAL "-")
    set(prefix "")
  endif()
  file(GLOB candidates RELATIVE "${LIGGGHTS_INCLUDE_DIR}" "${LIGGGHTS_INCLUDE_DIR}/${prefix}*.h")
  list(SORT candidates)
  set(content "")
  foreach(f IN LISTS candidates)
    if(f MATCHES "^style_")
      continue()
    endif()
    file(READ "${LIGGGHTS_INCLUDE_DIR}/${f}" text)
    string(FIND "${text}" "${tag}" pos)
    if(NOT pos EQUAL -1)
      string(APPEND content "#include \"${f}\"\n")
    endif()
  endforeach()
  set(target "${OUT_DIR}/style_${name}.h")
  # write only on change, so that a rebuild does not recompile everything
  if(EXISTS "${target}")
    file(READ "${target}" old)
  else()
    set(old "<none>")
  endif()
  if(NOT old STREQUAL content)
    file(WRITE "${target}" "${content}")
  endif()
endforeach()
# granular_styles.h wants the upstream whitelist; the project registers its own
# combinations, so this header is intentionally empty.
if(NOT EXISTS "${OUT_DIR}/style_contact_model.h")
  file(WRITE "${OUT_DIR}/style_contact_model.h" "")
endif()
file(WRITE "${OUT_DIR}/.stamp" "")
