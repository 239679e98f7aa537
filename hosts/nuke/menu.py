# Tutrace's entry in Nuke's node menu (Nodes > Tutrace > Trace Roto from Read). Put this
# folder on NUKE_PATH (or nuke.pluginAddPath it from ~/.nuke/init.py); the tutrace command
# line is found as TUTRACE_CLI, else `tutrace` on PATH.
import nuke

import tutrace_nuke

nuke.menu("Nodes").addCommand("Tutrace/Trace Roto from Read", tutrace_nuke.trace_selected_read)
