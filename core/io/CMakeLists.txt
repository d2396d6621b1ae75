# Sources of accelnav_core's io part.
target_sources(accelnav_core PRIVATE
)
