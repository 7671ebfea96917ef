"""The offline site: the reader's front door to every claim, figure, notebook, erratum and FMU.

``python -m gaitlab.site`` builds it with Sphinx and MyST-NB into ``results/site/``;
``gaitlab.site.browser`` checks it (and the notebook HTML) in headless Chromium.
"""
