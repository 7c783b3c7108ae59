"""nbgrader on the class hub, for every user's server (the spawner puts this folder on
JUPYTER_CONFIG_PATH): the course, its exchange, and who is handing in.

The lecturer's course folder is ~/course (a copy of the repository's course/, made at the
lecturer's first spawn); nbgrader reads that folder's own nbgrader_config.py as well.
"""

import os
from pathlib import Path

c = get_config()  # noqa: F821 (nbgrader provides it)

c.CourseDirectory.course_id = "polar2d"
if os.environ.get("POLAR2D_EXCHANGE"):
    c.Exchange.root = os.environ["POLAR2D_EXCHANGE"]

if os.environ.get("POLAR2D_ROLE") == "lecturer":
    c.CourseDirectory.root = str(Path.home() / "course")
elif os.environ.get("JUPYTERHUB_USER"):
    # A student hands in under the hub's name for them. nbgrader would take the Unix
    # user's name, which on this hub is the same for everyone (every server runs as the
    # user who started the hub), and on Kubernetes is "jovyan" for everyone.
    c.CourseDirectory.student_id = os.environ["JUPYTERHUB_USER"]

# Every server here runs as one Unix user, so the owner of a submission says nothing
# about who made it: nbgrader's check would warn on every honest submission.
c.ExchangeCollect.check_owner = False
