"""`python -m fbcli` runs the command line."""
import sys

from fbcli.cli import main

sys.exit(main())
