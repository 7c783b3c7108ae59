# Zero to JupyterHub (the JupyterHub Helm chart) for a course of 200: docs/hub.md,
# "A course of 200". Not run here (this machine has no Kubernetes); the sizes come from
# the numbers measured with `make hub` (docs/performance.md, "A class on the hub").
#
# The single-user image is this repository built by repo2docker, as Binder builds it:
# repo2docker reads environment.yml (the lessons, JupyterLab, Voila, the single-user
# server, nbgrader) and runs postBuild (installs polar2d and its settings). The
# repository goes to /srv/polar2d, outside the home that Kubernetes mounts over it:
#
#   repo2docker --no-run --user-name jovyan --target-repo-dir /srv/polar2d \
#       --image-name registry.example.org/course/polar2d:2025-1 .
#   docker push registry.example.org/course/polar2d:2025-1
#
#   helm upgrade --install course jupyterhub/jupyterhub --values hub/z2jh/values.yaml

singleuser:
  image:
    name: registry.example.org/course/polar2d
    tag: "2025-1"
  # the lessons into ~/polar2d-lessons (never over a student's edit), the lecturer's
  # ~/course, then the server: hub/singleuser.py
  cmd: ["python", "/srv/polar2d/hub/singleuser.py"]
  defaultUrl: /lab/tree/polar2d-lessons
  # one student with lesson 1 open: about 300 MB (docs/performance.md); room for a
  # second lesson's kernel before the limit stops a runaway cell
  memory:
    guarantee: 512M
    limit: 1G
  cpu:
    guarantee: 0.05
    limit: 1
  storage:
    capacity: 1Gi
    # nbgrader's exchange: one volume every server mounts (ReadWriteMany, e.g. NFS)
    extraVolumes:
      - name: nbgrader-exchange
        persistentVolumeClaim:
          claimName: nbgrader-exchange
    extraVolumeMounts:
      - name: nbgrader-exchange
        mountPath: /srv/nbgrader/exchange

hub:
  config:
    Authenticator:
      # the class list, and the lecturer; log in with the university's accounts
      # (an OAuthenticator or LTI from the learning platform), not a shared password
      admin_users: [lecturer]
      allowed_users: [lecturer]
  extraConfig:
    polar2d: |
      # what every server must know of the course (hub/polar2d_hub.py, course_env)
      def polar2d_course_environment(spawner):
          hub = "/srv/polar2d/hub"
          lecturer = spawner.user.name == "lecturer"
          config = [f"{hub}/jupyter"] if lecturer else [f"{hub}/jupyter/student", f"{hub}/jupyter"]
          env = {
              "JUPYTER_CONFIG_PATH": ":".join(config),
              "POLAR2D_ROLE": "lecturer" if lecturer else "student",
              "POLAR2D_EXCHANGE": "/srv/nbgrader/exchange",
          }
          if lecturer:
              env["POLAR2D_COURSE"] = "/srv/polar2d/course"
          spawner.environment = {**spawner.environment, **env}

      c.KubeSpawner.pre_spawn_hook = polar2d_course_environment

# a server nobody has used for an hour is stopped; its home stays
cull:
  enabled: true
  timeout: 3600
  every: 600

# 200 students log in within minutes of each other: the image is on every node before
# they do, and placeholders keep room for the first twenty while nodes are added
prePuller:
  hook:
    enabled: true
  continuous:
    enabled: true
scheduling:
  userScheduler:
    enabled: true
  podPriority:
    enabled: true
  userPlaceholder:
    enabled: true
    replicas: 20
