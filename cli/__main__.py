import sys

from fourrc.cli import main

sys.exit(main())
