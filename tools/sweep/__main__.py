import sys

from tools.sweep import main

sys.exit(main())
