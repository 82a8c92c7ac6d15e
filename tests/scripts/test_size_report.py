"""scripts/size_report.py counts what its header says it counts (issue 18, item 7).

Each case is a small C++ file whose logic-line count follows from the rule by hand: the lines
from a function's opening brace to its closing brace that hold code outside a braced data
initialiser (blank lines, comment-only lines and the inside of a table do not count).
"""

import os
import subprocess
import sys

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "size_report.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import size_report  # noqa: E402


def functions_of(tmp_path, source, name="f.cpp"):
    path = tmp_path / name
    path.write_text(source)
    functions, n_lines = size_report.scan(str(path))
    return {f[0]: f[2] for f in functions}, n_lines


def statements(n):
    return "".join(f"  x += {i};\n" for i in range(n))


def test_a_function_counts_its_brace_lines_and_each_statement(tmp_path):
    found, _ = functions_of(tmp_path, "int f(int x) {\n" + statements(10) + "  return x;\n}\n")
    assert found == {"f": 1 + 10 + 1 + 1}


def test_blank_lines_and_comments_do_not_count(tmp_path):
    body = "  // a comment\n\n  /* a block\n     comment */\n  x += 1;  // trailing\n"
    found, _ = functions_of(tmp_path, "void g(int& x) {\n" + body + "}\n")
    assert found == {"g": 3}


def test_a_table_counts_its_first_and_last_line(tmp_path):
    rows = "".join(f'      {{"key{i}", {i}.0, "doc {{}} {i}"}},\n' for i in range(100))
    source = ("const Table& t() {\n  static const Table table = {\n" + rows +
              "  };\n  return table;\n}\n")
    found, _ = functions_of(tmp_path, source)
    assert found == {"t": 5}  # {, table = {, };, return, }


def test_lambdas_and_blocks_count_toward_their_function(tmp_path):
    source = ("void h(std::vector<int>& v) {\n"
              "  auto twice = [](int a) -> int {\n"
              "    return 2 * a;\n"
              "  };\n"
              "  for (int& a : v) {\n"
              "    if (a > 0) {\n"
              "      a = twice(a);\n"
              "    } else {\n"
              "      a = 0;\n"
              "    }\n"
              "  }\n"
              "}\n")
    found, _ = functions_of(tmp_path, source)
    assert found == {"h": 12}


def test_braces_in_literals_do_not_open_blocks(tmp_path):
    source = ('std::string j() {\n  const char c = \'{\';\n  return std::string("}}{") + c +\n'
              '         R"raw({"a": {}})raw";\n}\nint k() {\n  return 1;\n}\n')
    found, _ = functions_of(tmp_path, source)
    assert found == {"j": 5, "k": 3}


def test_members_constructors_and_namespace_tables(tmp_path):
    source = ("namespace ns {\n"
              "const std::vector<int> kTable = {\n  1,\n  2,\n};\n"
              "struct S {\n  int a_, b_;\n  S(int a) : a_{a}, b_(a) {\n    a_ += 1;\n  }\n"
              "  int get() const { return a_; }\n};\n"
              "int S2::value() const noexcept {\n  return 2;\n}\n"
              "}  // namespace ns\n")
    found, _ = functions_of(tmp_path, source)
    assert found == {"S": 3, "get": 1, "S2::value": 3}


def test_the_limits_are_strict_and_check_fails_over_them(tmp_path):
    at_limit = "void at() {\n" + statements(58) + "}\n"  # 60 logic lines: not over
    over = "void over() {\n" + statements(59) + "}\n"  # 61: over
    (tmp_path / "a.cpp").write_text(at_limit + over)
    (tmp_path / "long.hpp").write_text("// x\n" * 401)
    (tmp_path / "ok.hpp").write_text("// x\n" * 400)
    build = tmp_path / "build-release"
    build.mkdir()
    (build / "skipped.cpp").write_text("// x\n" * 1000)
    result = subprocess.run([sys.executable, SCRIPT, "--check", str(tmp_path)],
                            capture_output=True, text=True)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "over" in result.stdout and "a.cpp:" in result.stdout
    assert " at\n" not in result.stdout
    assert "long.hpp" in result.stdout
    assert "ok.hpp" not in result.stdout and "skipped.cpp" not in result.stdout
    clean = subprocess.run([sys.executable, SCRIPT, "--check", str(tmp_path / "a.cpp"),
                            "--max-function", "61"], capture_output=True, text=True)
    assert clean.returncode == 0, clean.stdout
