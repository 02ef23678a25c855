"""The JSON Schemas of docs/schema/ against the program: every query the conformance cases and
the example queries hold, every answer `check` gives them with either backend, and `explain`'s
answers, validate."""

import json
import os
import pathlib
import subprocess

import jsonschema
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "docs" / "schema"
PROGRAM = os.environ.get("REGRASP_PROGRAM", "regrasp")


def validator(name):
    store = {}
    for path in SCHEMAS.glob("*.schema.json"):
        schema = json.loads(path.read_text())
        store[schema["$id"]] = schema
    jsonschema.Draft202012Validator.check_schema(store[name])
    resolver = jsonschema.RefResolver(base_uri=name, referrer=store[name], store=store)
    return jsonschema.Draft202012Validator(store[name], resolver=resolver)


QUERY_FILES = sorted((ROOT / "tests" / "data" / "conformance").glob("**/*cases.jsonl")) + sorted(
    (ROOT / "examples" / "queries").glob("*.jsonl"))


def run(command, path, *args):
    done = subprocess.run([PROGRAM, command, *args, str(path)], capture_output=True, text=True, check=False)
    return [json.loads(line) for line in done.stdout.splitlines()]


@pytest.mark.parametrize("path", QUERY_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_queries_and_answers_validate(path):
    queries = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    query_schema, answer_schema = validator("query.schema.json"), validator("answer.schema.json")
    for backend in ("exact", "sampled"):
        answers = run("check", path, "--backend", backend)
        assert len(answers) == len(queries)
        for query, answer in zip(queries, answers):
            answer_schema.validate(answer)
            if "error" not in answer:
                query_schema.validate(query)


def test_the_schemas_refuse_what_the_program_refuses():
    query_schema = validator("query.schema.json")
    good = {"query": "grasp", "polygon": "P1", "radius": {"factor": 25}, "grasp": [0.1, 0.35, 0.55, 0.8]}
    query_schema.validate(good)
    for bad in ({**good, "colour": "red"}, {**good, "grasp": [0.1, 0.2, 0.3]}, {**good, "query": "grip"},
                {**good, "radius": {"factor": 25, "r": 1}}):
        assert not query_schema.is_valid(bad), bad


def test_explanations_validate(tmp_path):
    lines = [
        {"query": "grasp", "polygon": [[0, 0], [4, 0], [4, 2], [0, 2]], "radius": "1/10",
         "grasp": [{"edge": 0, "lambda": "199/200"}, {"edge": 1, "lambda": "3/100"}, {"edge": 2, "lambda": "3/4"},
                   {"edge": 3, "lambda": "1/2"}]},
        {"query": "regrasp", "polygon": "P1", "radius": {"factor": 25}, "method": "sequential", "order": [0, 1, 2, 3],
         "mapping": "thesis", "from": [0.1, 0.3, 0.55, 0.8], "to": [0.15, 0.35, 0.6, 0.85], "t": "1/2", "stage": 1},
        {"query": "regrasp", "polygon": [[0, 0], [4, 0], [4, 2], [0, 2]], "radius": "1/10", "method": "parallel",
         "from": [{"edge": 0, "lambda": "199/200"}, {"edge": 1, "lambda": "1/10"}, {"edge": 2, "lambda": "3/4"},
                  {"edge": 3, "lambda": "1/2"}],
         "to": [{"edge": 0, "lambda": "199/200"}, {"edge": 1, "lambda": "3/100"}, {"edge": 2, "lambda": "3/4"},
                {"edge": 3, "lambda": "1/2"}], "t": "1/2"},
        {"query": "regrasp", "polygon": "P1", "radius": {"factor": 25}, "method": "parallel",
         "from": [0.1, 0.3, 0.55, 0.8], "to": [0.15, 0.35, 0.6, 0.85]},
        # A finger at the origin's notch of an L listed from its reflex vertex: both contacts.
        {"query": "grasp", "polygon": [[1, 1], [1, 3], [0, 3], [0, 0], [4, 0], [4, 1]], "radius": "1/5",
         "grasp": [0, 0.2773, 0.4329, 0.6457]},
    ]
    path = tmp_path / "explain.jsonl"
    path.write_text("".join(json.dumps(q) + "\n" for q in lines))
    schema = validator("explain.schema.json")
    for backend in ("exact", "sampled"):
        answers = run("explain", path, "--backend", backend)
        assert len(answers) == 5 and "error" in answers[3]
        assert "failing_interval" in answers[2]  # an invalid regrasp's
        assert [c["feature"] for c in answers[4]["fingers"][0]["contacts"]] == ["edge 5", "edge 0"]
        assert answers[4]["answer"]["contacts"] == [2, 1, 1, 1]
        for answer in answers:
            schema.validate(answer)
