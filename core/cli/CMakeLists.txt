# Sources of accelnav_core's cli part.
target_sources(accelnav_core PRIVATE
)
