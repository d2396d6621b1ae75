# Sources of accelnav_core's cli part: accelnav-cli's grammar and subcommands.
target_sources(accelnav_core PRIVATE
    options.cpp
    cli.cpp
    pipeline_options.cpp
    process_command.cpp
    simulate_command.cpp
    calibrate_command.cpp
    live_command.cpp
    report_command.cpp
    pivot_command.cpp
    closed_walk_command.cpp
)
