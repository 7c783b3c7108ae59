"""nbgrader's settings for this course folder: run nbgrader from here (``cd course``).

The course root is this folder (nbgrader's default: the folder it runs in), so
``source/``, ``release/``, ``submitted/``, ``autograded/`` and ``gradebook.db`` all live
here; the last four are made by nbgrader and are not committed.
"""

c = get_config()  # noqa: F821 (nbgrader provides it)

c.CourseDirectory.course_id = "polar2d"
# The hidden tests find whose work they grade from the folder they run in,
# autograded/<student id>/polar_handin/: keep nbgrader's default layout.
c.CourseDirectory.directory_structure = "{nbgrader_step}/{student_id}/{assignment_id}"
# A cell that runs longer than this is stopped and scores 0 (a loop that never ends).
c.ExecutePreprocessor.timeout = 60

# Autograde confines each submission to a private copy of its folder (Landlock on Linux,
# limits on memory and file size), runs the hidden tests in nbgrader's own process on the
# values the notebook hands over, and calls the answers' functions where polar2d cannot
# be used. See course/README.md, "What protects the grading".
from polar2d.handin.preprocessors import grade_outside_the_submission  # noqa: E402

grade_outside_the_submission(c)
