from spica.cli import main

raise SystemExit(main())
