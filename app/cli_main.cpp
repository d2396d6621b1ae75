// accelnav-cli: the estimator pipeline without the console (SPEC §7).

#include "cli/cli.h"

int main(int argc, char** argv)
{
    return accelnav::cli::run(argc, argv);
}
