"""derive/latency.py's critical path (cycles; docs/design.md 10.6), on statements whose chains are counted by
hand, and the solve form it makes derive choose: the adjugate's one division against LDL^T's n in a row."""
import sympy as sp

from derive.latency import DIV, OP, critical_path
from derive.model import Chain
from derive.systems import solve_form

a, b, c, d, x, y = sp.symbols("a b c d x y", real=True)


def test_a_product_in_a_sum_is_one_fused_operation():
    assert critical_path([], [a * b + c]) == OP
    assert critical_path([], [a * b * c + d]) == 2 * OP


def test_a_sum_of_n_terms_is_n_minus_one_additions_in_a_row():
    assert critical_path([], [a + b + c + d]) == 3 * OP


def test_a_quotient_waits_for_its_operands_and_the_division():
    assert critical_path([], [(a + b) / c]) == OP + DIV
    assert critical_path([], [1 / (a * b + c)]) == OP + DIV


def test_statements_chain_through_their_symbols():
    decls = [(x, a * b + c), (y, 1 / x)]
    assert critical_path(decls, [y * d + a]) == OP + DIV + OP
    assert critical_path(decls, [x + d]) == 2 * OP


def test_the_adjugate_waits_less_than_ldlt_for_two_and_three_links():
    for signs in ((1, -1), (1, -1, 1)):
        chain = Chain(signs=signs)
        form, costs = solve_form(chain, ("lagrangian",))
        assert costs["adjugate"][0] < costs["LDL^T"][0]
        assert form == "adjugate"


def test_the_printers_unevaluated_square_is_one_multiplication():
    square = sp.UnevaluatedExpr(sp.Mul(a, a, evaluate=False))
    assert critical_path([], [b * c - square]) == 2 * OP
    assert critical_path([], [sp.Pow(sp.UnevaluatedExpr(a), -1)]) == DIV
