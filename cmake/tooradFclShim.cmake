# Debian 12's libfcl-dev 0.7 exports the target `fcl` without a namespace; upstream may add
# `fcl::fcl` one day. Offer `fcl::fcl` in both cases so that toorad links one name.
if(NOT TARGET fcl::fcl)
  add_library(fcl::fcl INTERFACE IMPORTED)
  set_target_properties(fcl::fcl PROPERTIES INTERFACE_LINK_LIBRARIES fcl)
endif()
