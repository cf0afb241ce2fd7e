"""Sub-commands of the ``softsim`` CLI: each module here defines ``register(subparsers)``.

A module registers one or more parsers and sets ``func`` (taking the parsed namespace and returning
an exit code) with ``parser.set_defaults(func=...)``. The CLI discovers the modules itself, so a
new command is a new file here.
"""
