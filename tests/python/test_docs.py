"""The docs stay true to the repository: docs/cli.md is the command line's generated text; no doc
cites a file outside the repository; every relative link and every `docs/...md` named in
README.md and docs/ exists; every heading cited as docs/X.md, "Heading" exists; every
measurement log is dated and names the command that reproduces it; the examples under
examples/python/ run, and the tutorial shows them as they are."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"
MARKDOWN = [REPO / "README.md", *sorted(DOCS.rglob("*.md"))]
EXAMPLES = sorted((REPO / "examples" / "python").glob("*.py"))
SOURCE_DIRS = ("backends", "bindings", "core", "docs", "examples", "scripts", "tests", "fuzz")


def _rel(path: Path) -> str:
    return str(path.relative_to(REPO))


def _load_generator():
    spec = importlib.util.spec_from_file_location(
        "gen_cli_doc", REPO / "scripts" / "gen_cli_doc.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_cli_md_is_the_generated_text():
    expected = _load_generator().generate()
    assert (DOCS / "cli.md").read_text() == expected, (
        "docs/cli.md is out of date: python3 scripts/gen_cli_doc.py > docs/cli.md"
    )


# Every Markdown file a doc names, as a link or in its text: one of the repository's. A doc
# that names a document users do not have fails here, whatever its name.
# The repository's own (tracked) files, and the reports graspling writes into a run or study
# folder (graspling experiment's report.md, graspling study's summary.md).
REPO_MARKDOWN = {
    Path(f).name
    for f in subprocess.run(
        ["git", "ls-files", "*.md"], cwd=REPO, capture_output=True, text=True, check=True
    ).stdout.split()
} | {"report.md", "summary.md"}


def _outside(path: Path) -> list[str]:
    found = []
    for name in re.findall(r"(?<![\w/.-])((?:\.{1,2}/|/)?[\w./-]*[\w-]\.md)\b", path.read_text()):
        if name.startswith("/"):
            found.append(name)  # an absolute path: some machine's file, not the repository's
            continue
        here = (path.parent / name).resolve()
        if name.startswith("..") and not here.is_relative_to(REPO):
            found.append(name)  # climbs out of the repository
        elif Path(name).name not in REPO_MARKDOWN:
            found.append(name)
    return found


@pytest.mark.parametrize("path", MARKDOWN, ids=_rel)
def test_no_doc_cites_a_file_outside_the_repository(path):
    found = _outside(path)
    assert not found, f"{_rel(path)} names Markdown files the repository does not have: {found}"


def _targets(path: Path):
    """(what the doc says, the file it means) for every relative link and named docs/...md."""
    text = path.read_text()
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)  # code blocks are not links
    for m in re.finditer(r"\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)", text):
        target = m.group(1)
        if re.match(r"[a-zA-Z][a-zA-Z0-9+.-]*:", target) or target.startswith("#"):
            continue  # a URL or an anchor on the same page
        yield target, path.parent / target.split("#", 1)[0]
    for m in re.finditer(r"`(docs/[^`\s]+\.md)`", text):
        yield m.group(1), REPO / m.group(1)


@pytest.mark.parametrize("path", MARKDOWN, ids=_rel)
def test_links_and_named_docs_exist(path):
    missing = [said for said, target in _targets(path) if not target.exists()]
    assert not missing, f"{_rel(path)} names files that do not exist: {missing}"


def _headings(path: Path) -> list[str]:
    """A doc's headings, and the labels a section may also be cited by: a paragraph's or a list
    item's bold opening words, a list item's opening words."""
    text = re.sub(r"^```.*?^```", "", path.read_text(), flags=re.S | re.M)
    found = [m.group(1).strip() for m in re.finditer(r"^#{1,6}\s+(.+)$", text, flags=re.M)]
    found += re.findall(r"^\s*(?:[-*]\s+)?\*\*(.+?)\*\*", text, flags=re.M)
    found += re.findall(r"^\s*[-*]\s+(.+)$", text, flags=re.M)
    return found


def _heading_citations():
    """(citing file, doc, heading) for every `docs/X.md, "Heading"` in the repository's sources
    and docs, comment leaders and line breaks taken out."""
    pattern = re.compile(r'docs/([\w/-]+\.md),?\s*\\?"([^"\\]{2,80})\\?"')
    for d in SOURCE_DIRS:
        for f in sorted((REPO / d).rglob("*")):
            if not f.is_file() or f.suffix not in {".md", ".cpp", ".hpp", ".py", ".txt", ".cmake"}:
                continue
            if f == Path(__file__).resolve():
                continue
            text = f.read_text(errors="replace")
            text = re.sub(r"\n\s*(?:///?|#|\*)?\s*", " ", text)
            for m in pattern.finditer(text):
                yield f, m.group(1), m.group(2)
    readme = (REPO / "README.md").read_text().replace("\n", " ")
    for m in pattern.finditer(readme):
        yield REPO / "README.md", m.group(1), m.group(2)


def test_cited_headings_exist():
    broken = []
    for citing, doc, heading in _heading_citations():
        target = DOCS / doc
        if not target.exists():
            broken.append(f"{_rel(citing)}: docs/{doc} does not exist")
            continue
        if not any(h.strip("`").startswith(heading) or heading in h for h in _headings(target)):
            broken.append(f'{_rel(citing)}: docs/{doc}, "{heading}"')
    assert not broken, "citations of headings that no longer exist:\n" + "\n".join(broken)


COMMAND = re.compile(r"^\s*(?:\$\s*)?(graspling|bash scripts|python|build/)", re.M)
LOGS = sorted(p for p in (DOCS / "results").glob("*.md") if p.name != "README.md")


@pytest.mark.parametrize("path", LOGS, ids=lambda p: p.name)
def test_each_log_is_dated_and_names_its_command(path):
    m = re.fullmatch(r"(\d{4}-\d{2}-\d{2})-[a-z0-9][a-z0-9-]*\.md", path.name)
    assert m, f"{path.name}: a log is named YYYY-MM-DD-topic.md"
    text = path.read_text()
    assert text.startswith(f"# {m.group(1)}"), f"{path.name}: the title starts with its date"
    fenced = re.search(r"^```(?:sh|bash|console|shell)\n", text, re.M)
    assert fenced or COMMAND.search(text), f"{path.name}: no command that reproduces it"


def test_the_results_index_lists_every_log():
    index = (DOCS / "results" / "README.md").read_text()
    missing = [p.name for p in LOGS if f"]({p.name})" not in index]
    assert not missing, f"docs/results/README.md does not list {missing}"


def test_pictures_are_small():
    big = [p.name for p in (DOCS / "images").glob("*.png") if p.stat().st_size > 150_000]
    assert not big, f"docs/images: over 150 KB: {big}"


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_python_example_runs(example, backend):
    # Deprecation warnings as errors: an example uses the API as it is now.
    r = subprocess.run(
        [sys.executable, "-W", "error::DeprecationWarning", str(example), backend],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=REPO,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip(), f"{example.name} printed nothing"


def test_the_meissner_example_feels_the_target(backend):
    example = REPO / "examples" / "python" / "meissner_during_reach.py"
    out = subprocess.run(
        [sys.executable, str(example), backend], capture_output=True, text=True, timeout=300
    ).stdout
    rows = [line.split("[", 1)[1].rstrip("]").split() for line in out.splitlines()]
    forces = [[float(v) for v in row] for row in rows]
    assert len(forces) == 30 and all(len(f) == 9 for f in forces)
    assert max(forces[0]) == 0.0  # the hand starts off the target
    assert max(forces[-1]) > 0.05  # the closed hand presses with the thumb's pad


def test_the_scene_example_feels_the_target(backend):
    example = REPO / "examples" / "python" / "build_a_scene.py"
    out = subprocess.run(
        [sys.executable, str(example), backend], capture_output=True, text=True, timeout=300
    ).stdout
    rows = [line.split() for line in out.splitlines()[1:]]
    forces = [[float(v) for v in row[1:]] for row in rows]
    assert len(forces) == 20 and all(len(f) == 3 for f in forces)
    assert max(f[2] for f in forces[:12]) > 0.05  # the thumb's pad meets the target on the way
    assert min(forces[-1]) > 0.05  # the closed hand presses with every pad


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_the_tutorial_shows_the_example_as_it_is(example):
    code = example.read_text()
    code = code[code.index("import ") :].rstrip("\n")  # the example without its docstring
    assert code in (DOCS / "tutorial.md").read_text(), (
        f"docs/tutorial.md's copy of {_rel(example)} differs from the file"
    )


def test_the_tutorial_shows_the_cpp_program_as_examples_reach_cpp():
    code = (REPO / "examples" / "reach.cpp").read_text()
    code = code[code.index("#include") :].rstrip("\n")  # without the opening comment
    assert code in (DOCS / "tutorial.md").read_text(), (
        "docs/tutorial.md's main.cpp differs from examples/reach.cpp"
    )
