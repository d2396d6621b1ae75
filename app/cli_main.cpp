// accelnav-cli: the estimator pipeline without the console (docs/cli.md).

#include "cli/cli.h"

int main(int argc, char** argv)
{
    return accelnav::cli::run(argc, argv);
}
