from spica.cli import console

raise SystemExit(console())
