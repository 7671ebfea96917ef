"""Sphinx settings of the site.  The staged source tree's conf.py calls ``settings``.

Chosen for a reader offline, from file://, on any machine:
- MyST-NB renders the pipeline's executed notebooks as they are (no re-execution);
- MathJax comes from the lock (sphinx-mathjax-offline), and its SVG output is used,
  because CHTML loads web fonts, which Chromium refuses to fetch from file:// (CORS);
- the search page shows no summaries: Sphinx fetches them with fetch(), which
  file:// refuses; the index itself (searchindex.js) is a plain script and works;
- no "last updated" stamp, no source links: same inputs, same bytes.
"""
from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).parent


def settings(provenance: dict[str, str]) -> dict:
    return {
        "project": "gaitlab",
        "copyright": "the gaitlab authors",
        "author": "the gaitlab authors",
        "extensions": ["myst_nb", "sphinx-mathjax-offline"],
        "myst_enable_extensions": ["dollarmath", "amsmath", "colon_fence"],
        "myst_heading_anchors": 3,
        "nb_execution_mode": "off",
        # sympy's LaTeX outputs come as $...$ / $$...$$; MathJax only looks inside math and output elements
        "mathjax3_config": {"tex": {"inlineMath": [["$", "$"], ["\\(", "\\)"]],
                                 "displayMath": [["$$", "$$"], ["\\[", "\\]"]], "processEscapes": True}},
        "nb_merge_streams": True,
        "exclude_patterns": ["_build", "**.ipynb_checkpoints"],
        "html_theme": "alabaster",
        "html_theme_options": {"page_width": "1200px", "sidebar_width": "220px", "fixed_sidebar": False,
                            "show_powered_by": False},
        "html_sidebars": {"**": ["about.html", "navigation.html", "searchbox.html"]},
        "html_static_path": [str(HERE / "static")],
        "html_css_files": ["site.css"],
        "templates_path": [str(HERE / "templates")],
        "html_context": {"provenance": provenance},
        "html_copy_source": False,
        "html_show_sourcelink": False,
        "html_show_search_summary": False,
        "html_last_updated_fmt": None,
        "html_title": "gaitlab: three papers on impacting legged machines, reproduced",
        "suppress_warnings": ["mystnb.unknown_mime_type"],
    }


def setup(app) -> None:
    """Called by the staged conf.py's setup(), after the extensions' own."""
    app.connect("builder-inited", _use_svg_mathjax)
    # MathJax on every page, not only on pages with math: navigation titles carry math too
    app.set_html_assets_policy("always")


def _use_svg_mathjax(app) -> None:
    """After sphinx-mathjax-offline set its CHTML path: the SVG build of the same local copy."""
    app.config.mathjax_path = "mathjax/tex-svg.js"
