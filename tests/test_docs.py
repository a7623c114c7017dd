"""The documentation's generated pages match the code, and the README stays a short newcomer's page."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_reference_page_is_what_the_registry_says():
    """docs/reference/plugins.md is generated; regenerate it with
    ``schemelab plugins --format markdown > docs/reference/plugins.md``."""
    from schemelab.plugin_listing import listing, markdown

    committed = (ROOT / "docs" / "reference" / "plugins.md").read_text()
    assert committed == markdown(listing()), "regenerate: schemelab plugins --format markdown > docs/reference/plugins.md"


def test_the_reference_page_follows_an_option_s_default():
    """Changing a default without regenerating the page is caught."""
    from schemelab.plugin_listing import listing, markdown

    entries = listing()
    option = entries["velocity_projection"][[p["name"] for p in entries["velocity_projection"]].index("pairwise-qp")]
    name, type_name, value, doc = option["options"][0]
    option["options"][0] = (name, type_name, 0.25, doc)
    assert markdown(entries) != (ROOT / "docs" / "reference" / "plugins.md").read_text()


def test_the_readme_is_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 200


def test_the_findings_numbers_are_the_baselines():
    """Every number the findings page quotes with a ``<!-- baseline: study/case/column -->`` mark is the
    stored regression value (tests/regression/<study>.yaml), to the digits quoted; so the page cannot
    drift from what the studies compute (the baselines themselves are checked by test_regression.py)."""
    import yaml

    from schemelab.study.baseline import QUOTE, quoted_as

    text = (ROOT / "docs" / "findings.md").read_text()
    quoted = QUOTE.findall(text)
    assert len(quoted) >= 600
    baselines = {}
    for value, study, case, column in quoted:
        if study not in baselines:
            baselines[study] = yaml.safe_load((ROOT / "tests" / "regression" / f"{study}.yaml").read_text())
        stored = baselines[study]["cases"][case][column]
        assert quoted_as(stored, value) == value, (study, case, column, stored)  # what --quotes would write


def test_quotes_are_rewritten_from_the_baselines_at_their_precision():
    """``python -m schemelab.study.baseline --quotes FILE`` puts each quoted number back to its baseline's
    value, with the decimals it was quoted with, and says which changed."""
    import yaml

    from schemelab.study.baseline import refresh_quotes

    stored = yaml.safe_load((ROOT / "tests" / "regression" / "paper-examples.yaml").read_text())
    case, values = next(iter(stored["cases"].items()))
    column, value = next((c, v) for c, v in values.items() if abs(v) > 1e-3)
    mark = f"<!-- baseline: paper-examples/{case}/{column} -->"
    text, changed = refresh_quotes(f"W2 {value + 1:.3f} {mark}, then {value:.1f} {mark}.")
    assert text == f"W2 {value:.3f} {mark}, then {value:.1f} {mark}."
    assert changed == [f"paper-examples/{case}/{column}: {value + 1:.3f} -> {value:.3f}"]


def test_the_gallery_page_is_generated_and_complete(tmp_path):
    """docs/gallery/index.md is what the gallery job writes for its entries (every figure and example:
    Figures 1-6, Examples 1 and 2, Proposition 3, Remark 4), and every picture it shows is there; one
    entry is regenerated from its study here to check the path from study to page."""
    import json

    from schemelab_plugins.jobs.gallery import ENTRIES, GalleryJob, page

    gallery = ROOT / "docs" / "gallery"
    made = json.loads((gallery / "gallery.json").read_text())
    assert [entry["key"] for entry in made] == [entry.key for entry in ENTRIES]
    assert (gallery / "index.md").read_text() == page(made)
    for entry in made:
        assert (gallery / entry["file"]).stat().st_size > 10_000
    text = " ".join(entry.title for entry in ENTRIES)
    for name in ("Figure 1", "Figure 2", "Figures 3–4", "Figures 5–6", "Example 1", "Example 2", "Proposition 3",
                 "Remark 4"):
        assert name in text
    config = GalleryJob.resolve({"work": str(tmp_path / "runs"), "only": ["figure-2"], "jobs": 2}, tmp_path)
    GalleryJob.execute(config, tmp_path)
    again = json.loads((tmp_path / "gallery.json").read_text())
    assert [e["key"] for e in again] == ["figure-2"] and (tmp_path / "figure-2.png").stat().st_size > 10_000
