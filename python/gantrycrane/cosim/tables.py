"""Markdown tables of a cycle's figures, one column per labelled run."""

from __future__ import annotations


class SideBySide:
    """Rows of figures for {label: metrics}: `row(name, f)` adds a row whose cells are
    f(metrics) in the labels' order; `markdown()` is the table."""

    def __init__(self, results):
        self.results = results
        self.rows = []

    def row(self, name, f):
        cells = " | ".join(f(self.results[k]) for k in self.results)
        self.rows.append(f"| {name} | {cells} |")

    def markdown(self):
        labels = list(self.results)
        head = "| | " + " | ".join(labels) + " |\n|---|" + "---|" * len(labels)
        return head + "\n" + "\n".join(self.rows)
