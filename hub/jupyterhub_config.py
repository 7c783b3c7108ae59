"""JupyterHub for a class on this machine; `make hub` runs it (through hub/launch.py).

The settings come from the environment (HUB_PASSWORD, HUB_PORT, HUB_CLASS, ...: see
polar2d_hub.py); what they set is in polar2d_hub.configure. The Littlest JupyterHub and
Zero to JupyterHub take the same pieces with their own spawner and authenticator
(docs/hub.md).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import polar2d_hub  # noqa: E402

c = get_config()  # noqa: F821 (JupyterHub provides it)

try:
    settings = polar2d_hub.Settings.from_environ()
except polar2d_hub.HubConfigError as exc:
    sys.exit(f"make hub: {exc}")
polar2d_hub.configure(c, settings)
