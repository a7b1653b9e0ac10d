"""scripts/circles.py: finds files that import each other (directly or round a loop) in
tiny crate trees, follows re-exports to the defining file, and leaves test modules out.
Run by scripts/check.sh: python3 -m unittest discover -s scripts/tests"""

import importlib.util
import io
import os
import tempfile
import textwrap
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = importlib.util.spec_from_file_location("circles", os.path.join(HERE, "..", "circles.py"))
circles = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(circles)


class Circles(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.src = os.path.join(self.tmp.name, "src")

    def tearDown(self):
        self.tmp.cleanup()

    def tree(self, files):
        for name, text in files.items():
            path = os.path.join(self.src, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(textwrap.dedent(text))

    def found(self):
        """The circles as sets of file names relative to src/."""
        edges = circles.crate_edges(self.src)
        return [{os.path.relpath(f, self.src) for f in comp} for comp in circles.circles(edges)]

    def edges(self):
        edges = circles.crate_edges(self.src)
        rel = lambda f: os.path.relpath(f, self.src)
        return {(rel(a), rel(b)) for a, targets in edges.items() for b in targets}

    def test_two_files_using_each_other_are_a_circle(self):
        self.tree({
            "lib.rs": "pub mod a;\npub mod b;\n",
            "a.rs": "use crate::b::B;\npub struct A;\n",
            "b.rs": "pub struct B;\npub fn f() -> crate::a::A { crate::a::A }\n",
        })
        self.assertEqual(self.found(), [{"a.rs", "b.rs"}])

    def test_a_loop_of_three_is_one_circle(self):
        self.tree({
            "lib.rs": "mod a;\nmod b;\nmod c;\n",
            "a.rs": "use crate::b::B;\npub struct A;\n",
            "b.rs": "use super::c::C;\npub struct B;\n",
            "c.rs": "pub struct C;\nfn g() { let _ = crate::a::A; }\n",
        })
        self.assertEqual(self.found(), [{"a.rs", "b.rs", "c.rs"}])

    def test_a_chain_is_not_a_circle(self):
        self.tree({
            "lib.rs": "mod a;\nmod b;\nmod c;\npub use a::A;\n",
            "a.rs": "use crate::b::B;\npub struct A(B);\n",
            "b.rs": "use crate::c::C;\npub struct B(C);\n",
            "c.rs": "pub struct C;\n",
        })
        self.assertEqual(self.found(), [])
        self.assertEqual(self.edges(), {("lib.rs", "a.rs"), ("a.rs", "b.rs"), ("b.rs", "c.rs")})

    def test_names_inside_a_group_import_are_uses(self):
        self.tree({
            "lib.rs": "mod a;\nmod m;\n",
            "a.rs": "use crate::{m::{inner::I, M}, lib_item};\npub struct A;\n",
            "m/mod.rs": "pub mod inner;\npub struct M;\n",
            "m/inner.rs": "use crate::a::A;\npub struct I;\n",
        })
        self.assertEqual(self.found(), [{"a.rs", "m/inner.rs"}])
        self.assertIn(("a.rs", "m/mod.rs"), self.edges())

    def test_a_test_module_may_import_anything(self):
        self.tree({
            "lib.rs": "mod a;\nmod b;\n",
            "a.rs": "use crate::b::B;\npub struct A;\n",
            "b.rs": textwrap.dedent("""\
                pub struct B;
                #[cfg(test)]
                mod tests {
                    use crate::a::A;
                    #[test]
                    fn builds() { let _ = A; }
                }
                """),
        })
        self.assertEqual(self.found(), [])

    def test_a_file_reached_only_from_a_test_module_is_left_out(self):
        self.tree({
            "lib.rs": "mod a;\n#[cfg(test)]\n#[path = \"a_tests.rs\"]\nmod a_tests;\n",
            "a.rs": "pub struct A;\nfn f() { let _ = crate::a_tests::helper; }\n",
            "a_tests.rs": "use crate::a::A;\npub fn helper() {}\n",
        })
        self.assertEqual(self.found(), [])

    def test_a_re_export_is_followed_to_the_defining_file(self):
        # a.rs names crate::B, which lib.rs only re-exports from b.rs: the use is of b.rs,
        # so lib.rs (which uses a.rs and b.rs) closes no circle.
        self.tree({
            "lib.rs": "mod a;\nmod b;\npub use a::A;\npub use b::B;\n",
            "a.rs": "use crate::B;\npub struct A(B);\n",
            "b.rs": "pub struct B;\n",
        })
        self.assertEqual(self.found(), [])
        self.assertIn(("a.rs", "b.rs"), self.edges())

    def test_an_item_defined_in_lib_rs_closes_a_circle(self):
        self.tree({
            "lib.rs": "mod a;\npub use a::A;\npub struct Error;\n",
            "a.rs": "pub struct A(crate::Error);\n",
        })
        self.assertEqual(self.found(), [{"lib.rs", "a.rs"}])

    def test_super_super_and_self_paths_resolve(self):
        self.tree({
            "lib.rs": "mod top;\n",
            "top/mod.rs": "mod mid;\nmod other;\npub fn f() {}\n",
            "top/mid/mod.rs": "mod leaf;\n",
            "top/mid/leaf.rs": "use super::super::other::O;\nfn g() { self::h(); super::super::f(); }\nfn h() {}\n",
            "top/other.rs": "pub struct O;\n",
        })
        self.assertEqual(self.edges(), {("top/mid/leaf.rs", "top/other.rs"), ("top/mid/leaf.rs", "top/mod.rs")})

    def test_a_glob_import_uses_only_the_names_mentioned(self):
        self.tree({
            "lib.rs": "mod a;\nmod b;\nmod c;\n",
            "a.rs": "pub use crate::b::*;\npub use crate::c::C;\n",
            "b.rs": "use crate::a::*;\npub struct B;\nfn f() -> C { C }\n",
            "c.rs": "pub struct C;\n",
        })
        self.assertEqual(self.found(), [])
        self.assertIn(("b.rs", "c.rs"), self.edges())

    def test_a_parent_calling_a_child_that_uses_the_parent_is_a_circle(self):
        self.tree({
            "lib.rs": "mod m;\n",
            "m/mod.rs": "mod child;\npub struct Shared;\nfn f() { child::g(); }\n",
            "m/child.rs": "use super::Shared;\npub fn g() {}\n",
        })
        self.assertEqual(self.found(), [{"m/mod.rs", "m/child.rs"}])

    def test_report_prints_each_circle_and_counts_them(self):
        self.tree({
            "lib.rs": "mod a;\nmod b;\n",
            "a.rs": "use crate::b::B;\npub struct A;\n",
            "b.rs": "use crate::a::A;\npub struct B;\n",
        })
        out = io.StringIO()
        self.assertEqual(circles.report([self.src], out), 1)
        lines = out.getvalue().splitlines()
        self.assertTrue(lines[0].startswith("circle (2 files): "))
        self.assertTrue(any("a.rs -> " in line and "crate::b::B" in line for line in lines))
        self.assertTrue(lines[-1].startswith("1 import circle(s)"))

    def test_comments_and_strings_are_not_uses(self):
        self.tree({
            "lib.rs": "mod a;\nmod b;\n",
            "a.rs": "use crate::b::B;\npub struct A;\n",
            "b.rs": "/// See [`crate::a::A`].\npub struct B;\nconst S: &str = \"crate::a::A\";\n",
        })
        self.assertEqual(self.found(), [])


if __name__ == "__main__":
    unittest.main()
