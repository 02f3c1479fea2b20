from hullsim.ui.cli import main

raise SystemExit(main())
