"""The JUnit writer writes what ElementTree would (its bytes), and XML that parses, whatever
the names hold."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from hypothesis import given, settings
from hypothesis import strategies as st

from ergofatigue.errors import Problem
from ergofatigue.pipeline.batch import Checked
from ergofatigue.render.junit import junit_xml, xml_text
from tests.batched import examples, many


def reference_junit_xml(checked, suite_name: str = "ergofatigue") -> str:
    """The same document through ElementTree (the writer before it was made light)."""
    cases, failures, errors, skipped = [], 0, 0, 0
    for file in checked:
        case = ET.Element("testcase", classname=suite_name, file=xml_text(str(file.path)))
        if file.problems:
            errors += 1
            case.set("name", xml_text(str(file.path)))
            detail = "\n".join(str(p) for p in file.problems)
            error = ET.SubElement(
                case, "error", message=xml_text(str(file.problems[0])), type="invalid task file"
            )
            error.text = xml_text(detail)
        else:
            case.set("name", xml_text(f"{file.path}: {file.name}"))
            properties = ET.SubElement(case, "properties")
            ET.SubElement(properties, "property", name="criteria_policy", value=file.policy)
            for action in file.unevaluated:
                ET.SubElement(properties, "property", name="unevaluated", value=xml_text(action))
            if file.unmet:
                failures += 1
                failure = ET.SubElement(
                    case, "failure", message=xml_text(file.unmet[0]), type="criterion not met"
                )
                failure.text = xml_text("\n".join(file.unmet))
            elif file.policy == "none":
                skipped += 1
                ET.SubElement(case, "skipped", message="criteria: [] (not judged)")
        cases.append(case)
    counts = {"tests": str(len(cases)), "failures": str(failures), "errors": str(errors)}
    root = ET.Element("testsuites", name=suite_name, **counts)
    suite = ET.SubElement(root, "testsuite", name=suite_name, **counts, skipped=str(skipped))
    suite.extend(cases)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


names = st.text(min_size=1, max_size=30)  # any characters: quotes, &, <, line breaks, NUL, ESC
problems = st.builds(Problem, names, st.text(max_size=10), names, st.none() | st.integers(1, 99))
files = st.one_of(
    st.builds(
        Checked, names, names, st.tuples(), st.lists(problems, min_size=1, max_size=3).map(tuple)
    ),
    st.builds(
        Checked,
        names,
        names,
        st.lists(names, max_size=3).map(tuple),
        st.tuples(),
        st.sampled_from(["task", "project", "built-in"]),
    ),
    # criteria: [] (policy "none"): nothing is judged, so nothing is unmet.
    st.builds(Checked, names, names, st.tuples(), st.tuples(), st.just("none")),
)


# 300 reports, 20 per hypothesis example (tests/batched.py).
@settings(max_examples=examples(300), deadline=None)
@given(many(st.lists(files, max_size=5)))
def test_the_writer_writes_what_elementtree_writes_and_it_parses(reports):
    for checked in reports:
        text = junit_xml(checked)
        assert text == reference_junit_xml(checked)
        root = ET.fromstring(text.encode())
        assert len(root.findall("testsuite/testcase")) == len(checked)


def test_characters_xml_cannot_hold_are_escaped():
    checked = [Checked("evil\x1b[31m.yaml", "bad \x00 name\ud800", ("unmet \x07",), ())]
    root = ET.fromstring(junit_xml(checked).encode())
    (case,) = root.iter("testcase")
    assert case.get("name") == "evil\\x1b[31m.yaml: bad \\x00 name\\ud800"
    assert case.find("failure").get("message") == "unmet \\x07"
