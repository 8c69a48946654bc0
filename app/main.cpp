// lookbench: a subcommand runs headless (no display server, no Qt GUI); no subcommand opens the editor.
#include "cli/cli.h"
#include "core/interrupt_cleanup.h"
#include "editor/editor_main.h"

int main(int argc, char** argv)
{
    // Before any thread starts: an interrupted write leaves no temporary file behind.
    lookbench::installInterruptCleanup();
    if (lookbench::cli::isCliInvocation(argc, argv))
        return lookbench::cli::run(argc, argv);
    return lookbench::editor::run(argc, argv);
}
