# pre-commit install: the checks of `make lint` on every commit (the same pinned versions).
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff
        args: [--fix]
        files: ^(python|tests|bench|tools)/
      - id: ruff-format
        files: ^(python|tests|bench|tools)/
  - repo: https://github.com/pre-commit/mirrors-clang-format
    rev: v18.1.8
    hooks:
      - id: clang-format
        types_or: [c++]
  - repo: https://github.com/codespell-project/codespell
    rev: v2.4.3
    hooks:
      - id: codespell
        files: ^(python|cpp|tests|bench|tools|apps)/|^README.md$
