"""Two painters of one scene: :mod:`.mpl` (matplotlib: files, GIF and HTML export,
static figures) and :mod:`.canvas` (the browser, live). Import them by name:
``polar2d.paint.canvas`` needs ipycanvas, ``polar2d.paint.mpl`` only matplotlib.
"""
