# Sources of accelnav_core's acquisition part.
target_sources(accelnav_core PRIVATE
)
