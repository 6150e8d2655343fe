"""`python -m legbots_cli` runs the CLI."""

from legbots_cli.main import app

app(prog_name="legbots")
