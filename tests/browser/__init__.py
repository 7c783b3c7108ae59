"""Real-browser tests: JupyterLab and Voilà in headless Chromium (marker ``browser``)."""
