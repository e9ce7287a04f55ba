"""Grounding a program over a set of constants: the paper's Π|_D.

Section "Answer Set Programming with Variables" defines, for a rule r and a set
of constants 𝒟, ``r|_𝒟 = { rσ | σ is a complete variable assignment for r over 𝒟 }``
and ``Π|_𝒟 = ⋃_{r∈Π} r|_𝒟``. Two modes compute it, both through clingo:

``exact``
    The definition read literally. Every rule is instantiated with every
    assignment of its variables to constants of D (including variables that are
    local to a choice element); built-in comparisons and arithmetic are
    evaluated by clingo, and an instance is kept iff its comparisons hold.
    Rules without variables are kept as they are, even when they mention
    constants outside D. Positive and negative body atoms are *not* consulted:
    an instance whose body can never hold is still a rule of Π|_D.

``clingo``
    clingo's own (intelligent) grounding of Π with every variable guarded by D
    (``X`` may only take a value whose constants lie in D). clingo instantiates
    a rule only where its positive body atoms are possibly derivable and its
    negative body atoms are not facts, so Π|_D in this mode is a subset of the
    exact one with the same answer sets; bodies are kept whole (clingo's removal
    of fact atoms from bodies is not applied), so dependency arcs to facts stay.

Both modes follow the same mechanics: each rule ``r_i`` is compiled into a meta
rule ``__rl_i(i, σ) :- guards, ...`` whose instances are exactly the kept
assignments σ, and a record ``__rl_r(i, σ, head, pos, neg, bounds)`` whose
arguments clingo evaluates (arithmetic, intervals, ``#const``); the engine never
evaluates a term itself. An instance whose terms are undefined (``a+1``) is
dropped, as clingo drops it.

Details that matter for the theory (see ``docs/definitions.md``):

* intervals and pools are syntactic sugar: ``p(1..3).`` is three rules in both
  modes, whatever D is; an interval's values need not be in D;
* a choice element's condition must be decided at grounding time (its atoms
  are facts or underivable, as for domain predicates); elements whose condition
  holds are kept and the condition is dropped;
* classical negation ``-p`` is an atom of its own and every pair ``p``, ``-p``
  of atoms of the ground program gets the constraint ``:- p, -p.``;
* anonymous variables ``_`` are ordinary variables, except in negative literals,
  where clingo's projection semantics differs from instantiation and they are refused.

>>> from reduction_lab.syntax import parse_program
>>> from clingo import Function
>>> program = parse_program("f(a). f(b). g(a,b). :- g(X,Y), f(X), f(Y).")
>>> print(ground(program, [Function("a")]).text(), end="")
f(a).
f(b).
g(a,b).
:- f(a), g(a,a).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import clingo
from clingo import Symbol, SymbolType, ast

from reduction_lab.errors import GroundingLimitError, ReductionLabError, UnsupportedConstructError
from reduction_lab.ground_program import GroundingMode, GroundProgram, GroundRule
from reduction_lab.herbrand import constants_of, herbrand_universe
from reduction_lab.syntax import Program, location_of

_T = ast.ASTType
_CMP = ast.ComparisonOperator

DEFAULT_MAX_GROUND_RULES = 1_000_000
"""Default limit on the size of a ground program (raise with ``--max-ground-rules``)."""


@dataclass(frozen=True)
class _Element:
    """A choice element ``atom : condition`` after rewriting."""

    local_variables: tuple[str, ...]
    guarded_variables: tuple[str, ...]
    bindings: tuple[str, ...]
    atom: ast.AST
    positive: tuple[ast.AST, ...]
    negative: tuple[ast.AST, ...]
    builtins: tuple[str, ...]


@dataclass(frozen=True)
class _RulePlan:
    """A rule of Π prepared for instantiation."""

    index: int
    source: ast.AST
    variables: tuple[str, ...]
    guarded_variables: tuple[str, ...]
    bindings: tuple[str, ...]
    head: ast.AST | None
    choice: bool
    positive: tuple[ast.AST, ...]
    negative: tuple[ast.AST, ...]
    builtins: tuple[str, ...]
    elements: tuple[_Element, ...]
    lower: str | None
    upper: str | None


def ground(
    program: Program,
    domain: Iterable[Symbol] | None = None,
    mode: GroundingMode = "exact",
    max_rules: int = DEFAULT_MAX_GROUND_RULES,
) -> GroundProgram:
    """Π|_D for D = ``domain`` (HU(Π) when ``None``) in the given mode.

    Raises :class:`GroundingLimitError` when the ground program would exceed
    ``max_rules`` rules (in ``exact`` mode this is checked before grounding, from
    the number of assignments to enumerate).
    """
    if mode not in ("exact", "clingo"):
        raise ReductionLabError(f"--mode: unknown grounding mode '{mode}' (exact or clingo)")
    constants = herbrand_universe(program) if domain is None else frozenset(domain)
    plans = [_plan(index, rule) for index, rule in enumerate(program.rules)]
    if mode == "exact":
        _check_exact_size(plans, len(constants), max_rules)
    function_free = _is_function_free(program)
    needs_facts = mode == "clingo" or any(
        element.positive or element.negative for plan in plans for element in plan.elements
    )
    lines = [str(definition) for definition in program.definitions]
    lines += [f"__rl_dom({constant})." for constant in sorted(constants)]
    guard = _guard_literal if function_free else _callback_guard_literal
    if needs_facts:
        lines += [_guarded_rule(plan, guard) for plan in plans]
    encode = _atom_record if _const_names_clash(program) else _atom_term
    decode = _decode_atom if encode is _atom_record else _identity
    for plan in plans:
        lines += _meta_rules(plan, mode, guard, encode)
    control = clingo.Control(["--warn=none"])
    try:
        control.add("base", [], "\n".join(lines))
        control.ground([("base", [])], context=_DomainContext(constants))
    except RuntimeError as error:
        raise ReductionLabError(f"clingo could not ground the program: {error}") from None
    rules = _read_rules(control, plans, needs_facts, max_rules, decode)
    return GroundProgram.from_rules(rules, constants, mode)


class _DomainContext:
    """clingo context for ``@rl_in_domain(X)``: every constant of X lies in D."""

    def __init__(self, constants: frozenset[Symbol]) -> None:
        self._constants = constants

    def rl_in_domain(self, value: Symbol) -> Symbol:
        inside = all(constant in self._constants for constant in constants_of(value))
        return clingo.Number(1 if inside else 0)


def _guard_literal(variable: str) -> str:
    return f"__rl_dom({variable})"


def _callback_guard_literal(variable: str) -> str:
    return f"1 = @rl_in_domain({variable})"


def _is_function_free(program: Program) -> bool:
    """No compound term inside an atom's arguments (then every value is a constant)."""
    compound = False

    class Finder(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:
            symbol = atom.symbol
            if symbol.ast_type == _T.UnaryOperation:
                symbol = symbol.argument
            if symbol.ast_type == _T.Function:
                for argument in symbol.arguments:
                    self.visit_term(argument)
            return atom

        def visit_term(self, term: ast.AST) -> None:
            nonlocal compound
            if term.ast_type == _T.Function and term.arguments:
                compound = True
            elif term.ast_type == _T.SymbolicTerm and term.symbol.type == SymbolType.Function:
                compound = compound or bool(term.symbol.arguments) or term.symbol.name == ""
            for key in ("argument", "left", "right"):
                if key in term.keys():  # noqa: SIM118 (a clingo AST node, not a dict)
                    self.visit_term(getattr(term, key))

    finder = Finder()
    for rule in program.rules:
        finder(rule)
    # #const values may be compound too.
    for definition in program.definitions:
        if definition.value.ast_type == _T.Function and definition.value.arguments:
            compound = True
    return not compound


# --- planning: rewrite a rule into variables, bindings and literal lists -------------


class _Fresh:
    def __init__(self, prefix: str) -> None:
        self._prefix = prefix
        self._count = itertools.count()

    def __call__(self) -> str:
        return f"{self._prefix}{next(self._count)}"


def _replace_terms(
    node: ast.AST, fresh: _Fresh, bindings: list[str], anonymous: list[str]
) -> ast.AST:
    """Replace intervals by fresh variables (recording ``V = l..u``) and ``_`` by fresh names."""

    class Replacer(ast.Transformer):
        def visit_Interval(self, term: ast.AST) -> ast.AST:
            name = fresh()
            bindings.append(f"{name} = {term}")
            return ast.Variable(term.location, name)

        def visit_Variable(self, term: ast.AST) -> ast.AST:
            if term.name == "_":
                name = fresh()
                anonymous.append(name)
                return ast.Variable(term.location, name)
            return term

    return Replacer()(node)


def _variables(nodes: Iterable[ast.AST]) -> list[str]:
    names: list[str] = []

    class Collector(ast.Transformer):
        def visit_Variable(self, term: ast.AST) -> ast.AST:
            if term.name not in names:
                names.append(term.name)
            return term

    collector = Collector()
    for node in nodes:
        collector(node)
    return names


def _split_body(
    literals: Iterable[ast.AST],
) -> tuple[list[ast.AST], list[ast.AST], list[str]]:
    positive: list[ast.AST] = []
    negative: list[ast.AST] = []
    builtins: list[str] = []
    for literal in literals:
        atom = literal.atom
        if atom.ast_type == _T.SymbolicAtom:
            (positive if literal.sign == ast.Sign.NoSign else negative).append(atom)
        else:
            builtins.append(str(literal))
    return positive, negative, builtins


def _check_no_anonymous_in_negative(literals: Iterable[ast.AST]) -> None:
    for literal in literals:
        if literal.sign != ast.Sign.NoSign and "_" in _variables([literal.atom]):
            raise UnsupportedConstructError(
                "anonymous variable '_' in a negative literal (clingo projects it away, "
                "which is not an instantiation over D); name the variable and bind it",
                location_of(literal),
            )


def _plan(index: int, rule: ast.AST) -> _RulePlan:
    fresh = _Fresh(f"RL__{index}_")
    head = rule.head
    _check_no_anonymous_in_negative(rule.body)
    bindings: list[str] = []
    anonymous: list[str] = []
    body = [_replace_terms(literal, fresh, bindings, anonymous) for literal in rule.body]
    positive, negative, builtins = _split_body(body)
    lower = upper = None
    elements: list[_Element] = []
    if head.ast_type == _T.Aggregate:
        left = head.left_guard and _replace_terms(head.left_guard.term, fresh, bindings, anonymous)
        right = head.right_guard and _replace_terms(
            head.right_guard.term, fresh, bindings, anonymous
        )
        lower, upper = _bounds(head, left, right)
        global_nodes = [*body, *(term for term in (left, right) if term is not None)]
        global_variables = _variables(global_nodes)
        for element in head.elements:
            _check_no_anonymous_in_negative(element.condition)
            local_bindings: list[str] = []
            local_anonymous: list[str] = []
            atom = _replace_terms(element.literal.atom, fresh, local_bindings, local_anonymous)
            condition = [
                _replace_terms(c, fresh, local_bindings, local_anonymous) for c in element.condition
            ]
            c_positive, c_negative, c_builtins = _split_body(condition)
            local = [v for v in _variables([atom, *condition]) if v not in global_variables]
            interval_locals = {b.split(" = ", 1)[0] for b in local_bindings}
            elements.append(
                _Element(
                    local_variables=tuple(local),
                    guarded_variables=tuple(v for v in local if v not in interval_locals),
                    bindings=tuple(local_bindings),
                    atom=atom,
                    positive=tuple(c_positive),
                    negative=tuple(c_negative),
                    builtins=tuple(c_builtins),
                )
            )
        head_atom = None
        choice = True
        variables = global_variables
    else:
        head_atom = (
            _replace_terms(head.atom, fresh, bindings, anonymous)
            if head.atom.ast_type == _T.SymbolicAtom
            else None
        )
        choice = False
        variables = _variables([*(x for x in [head_atom] if x is not None), *body])
    interval_variables = {binding.split(" = ", 1)[0] for binding in bindings}
    return _RulePlan(
        index=index,
        source=rule,
        variables=tuple(variables),
        guarded_variables=tuple(v for v in variables if v not in interval_variables),
        bindings=tuple(bindings),
        head=head_atom,
        choice=choice,
        positive=tuple(positive),
        negative=tuple(negative),
        builtins=tuple(builtins),
        elements=tuple(elements),
        lower=lower,
        upper=upper,
    )


# How a guard `term op {...}` (left) bounds the count; a right guard `{...} op term` is
# the mirror image (`{...} < t` is `t > {...}`). Each entry: (lower, upper) as formats.
_LEFT_GUARD_BOUNDS = {
    _CMP.LessThan: ("{}+1", None),
    _CMP.LessEqual: ("{}", None),
    _CMP.Equal: ("{}", "{}"),
    _CMP.GreaterThan: (None, "{}-1"),
    _CMP.GreaterEqual: (None, "{}"),
}
_MIRRORED = {
    _CMP.LessThan: _CMP.GreaterThan,
    _CMP.LessEqual: _CMP.GreaterEqual,
    _CMP.Equal: _CMP.Equal,
    _CMP.GreaterThan: _CMP.LessThan,
    _CMP.GreaterEqual: _CMP.LessEqual,
}


def _bounds(
    head: ast.AST, left: ast.AST | None, right: ast.AST | None
) -> tuple[str | None, str | None]:
    """Lower and upper bound terms (clingo text) from a choice's guards."""
    lower: str | None = None
    upper: str | None = None
    guards = [(head.left_guard, left, False), (head.right_guard, right, True)]
    for guard, term, mirrored in guards:
        if term is None:
            continue
        operator = _MIRRORED[guard.comparison] if mirrored else guard.comparison
        low, up = _LEFT_GUARD_BOUNDS[operator]
        lower = low.format(f"({term})") if low is not None else lower
        upper = up.format(f"({term})") if up is not None else upper
    return lower, upper


def _check_exact_size(plans: list[_RulePlan], domain_size: int, max_rules: int) -> None:
    total = 0
    for plan in plans:
        total += domain_size ** len(plan.guarded_variables)
        for element in plan.elements:
            total += domain_size ** (len(plan.guarded_variables) + len(element.guarded_variables))
        if total > max_rules:
            raise GroundingLimitError(
                f"exact grounding over {domain_size} constants would enumerate more than "
                f"{max_rules} rule instances (rule at {location_of(plan.source)} alone has "
                f"{len(plan.guarded_variables)} variables); use --mode clingo or raise "
                f"--max-ground-rules"
            )


# --- the meta program ---------------------------------------------------------------


def _tuple(items: Iterable[str]) -> str:
    items = list(items)
    if len(items) == 1:
        return f"({items[0]},)"
    return "(" + ",".join(items) + ")"


def _atom_term(atom: ast.AST) -> str:
    """An atom as a term whose value is the ground atom itself (``-p(X,T-1)`` evaluates to it)."""
    return str(atom.symbol)


def _atom_record(atom: ast.AST) -> str:
    """An atom as the term ("name", (args), sign): clingo evaluates the arguments.

    Needed only when a 0-ary atom shares its name with a ``#const`` (which clingo would
    substitute in a term but not in an atom)."""
    symbol = atom.symbol
    sign = 1
    if symbol.ast_type == _T.UnaryOperation:
        symbol, sign = symbol.argument, 0
    if symbol.ast_type == _T.Function:
        name, arguments = symbol.name, [str(argument) for argument in symbol.arguments]
    elif symbol.ast_type == _T.SymbolicTerm and symbol.symbol.type == SymbolType.Function:
        name, arguments = symbol.symbol.name, [str(a) for a in symbol.symbol.arguments]
        sign = sign if symbol.symbol.positive else 1 - sign
    else:
        raise UnsupportedConstructError(f"'{symbol}' is not an atom", location_of(atom))
    return f'("{name}",{_tuple(arguments)},{sign})'


def _positive_literal(atom: ast.AST) -> str:
    return str(atom)


def _negative_literal(atom: ast.AST) -> str:
    return f"not {atom}"


def _join_body(parts: Iterable[str]) -> str:
    parts = [part for part in parts if part]
    return " :- " + ", ".join(parts) if parts else ""


def _guarded_rule(plan: _RulePlan, guard: type | object) -> str:
    """The rule with every variable guarded by D (clingo mode's program)."""
    guards = [guard(v) for v in plan.guarded_variables]  # type: ignore[operator]
    body = [
        *map(_positive_literal, plan.positive),
        *map(_negative_literal, plan.negative),
        *plan.builtins,
        *plan.bindings,
        *guards,
    ]
    if plan.choice:
        elements = []
        for element in plan.elements:
            condition = [
                *map(_positive_literal, element.positive),
                *map(_negative_literal, element.negative),
                *element.builtins,
                *element.bindings,
                *(guard(v) for v in element.guarded_variables),  # type: ignore[operator]
            ]
            elements.append(f"{element.atom}" + (": " + ", ".join(condition) if condition else ""))
        head = "{ " + "; ".join(elements) + " }"
    elif plan.head is not None:
        head = str(plan.head)
    else:
        head = ""
    text = head + _join_body(body)
    return (text if text else "#false") + "."


def _meta_rules(
    plan: _RulePlan, mode: GroundingMode, guard: object, encode: Callable[[ast.AST], str]
) -> list[str]:
    i = plan.index
    sigma = _tuple(plan.variables)
    guards = [
        (_guard_literal if mode == "exact" else guard)(v)  # type: ignore[operator]
        for v in plan.guarded_variables
    ]
    if mode == "exact":
        body = [*guards, *plan.builtins, *plan.bindings]
    else:
        body = [
            *map(_positive_literal, plan.positive),
            *map(_negative_literal, plan.negative),
            *plan.builtins,
            *plan.bindings,
            *guards,
        ]
    # A constraint's head is the empty tuple; a normal head is wrapped in a 1-tuple.
    head = _tuple([encode(plan.head)]) if plan.head is not None else "()"
    positive = _tuple(map(encode, plan.positive))
    negative = _tuple(map(encode, plan.negative))
    bounds = _tuple([plan.lower or "#inf", plan.upper or "#sup"]) if plan.choice else "()"
    lines = [
        f"__rl_i({i},{sigma}){_join_body(body)}.",
        f"__rl_r({i},{sigma},{head},{positive},{negative},{bounds}) :- __rl_i({i},{sigma}).",
    ]
    for j, element in enumerate(plan.elements):
        local = _tuple(element.local_variables)
        local_guards = [
            (_guard_literal if mode == "exact" else guard)(v)  # type: ignore[operator]
            for v in element.guarded_variables
        ]
        body = [f"__rl_i({i},{sigma})", *local_guards, *element.builtins, *element.bindings]
        if mode == "clingo":
            body += [*map(_positive_literal, element.positive)]
            body += [*map(_negative_literal, element.negative)]
        record = ",".join(
            [
                str(i),
                str(j),
                sigma,
                local,
                encode(element.atom),
                _tuple(map(encode, element.positive)),
                _tuple(map(encode, element.negative)),
            ]
        )
        lines.append(f"__rl_e({record}){_join_body(body)}.")
    return lines


# --- reading the instances back -------------------------------------------------------


def _const_names_clash(program: Program) -> bool:
    """Whether some 0-ary atom is named like a ``#const``."""
    constants = {definition.name for definition in program.definitions}
    if not constants:
        return False
    names: set[str] = set()

    class Collector(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:
            symbol = atom.symbol
            if symbol.ast_type == _T.UnaryOperation:
                symbol = symbol.argument
            if symbol.ast_type == _T.Function and not symbol.arguments:
                names.add(symbol.name)
            return atom

    collector = Collector()
    for rule in program.rules:
        collector(rule)
    return bool(names & constants)


def _identity(symbol: Symbol) -> Symbol:
    return symbol


def _decode_atom(record: Symbol) -> Symbol:
    name, arguments, sign = record.arguments
    return clingo.Function(name.string, arguments.arguments, sign.number == 1)


def _bound(value: Symbol, plan: _RulePlan) -> int | None:
    if value.type == SymbolType.Number:
        return value.number
    if value.type in (SymbolType.Infimum, SymbolType.Supremum):
        return None
    raise ReductionLabError(f"choice bound '{value}' is not an integer", location_of(plan.source))


def _read_rules(
    control: clingo.Control,
    plans: list[_RulePlan],
    check_facts: bool,
    max_rules: int,
    decode: Callable[[Symbol], Symbol],
) -> list[GroundRule]:
    atoms = control.symbolic_atoms
    elements: dict[tuple[int, Symbol], list[tuple[int, Symbol, Symbol, Symbol]]] = {}
    for atom in atoms.by_signature("__rl_e", 7):
        i, j, sigma, _local, head, positive, negative = atom.symbol.arguments
        elements.setdefault((i.number, sigma), []).append((j.number, head, positive, negative))

    def condition_holds(plan: _RulePlan, positive: Symbol, negative: Symbol) -> bool:
        holds = True
        for record, wanted in ((positive, True), (negative, False)):
            for item in record.arguments:
                condition_atom = decode(item)
                entry = atoms[condition_atom] if check_facts else None
                if entry is not None and not entry.is_fact:
                    raise UnsupportedConstructError(
                        f"the condition atom {condition_atom} of a choice element is not decided "
                        "at grounding time (only domain predicates may occur in conditions)",
                        location_of(plan.source),
                    )
                is_true = entry is not None
                if is_true != wanted:
                    holds = False
        return holds

    indexed: list[tuple[int, GroundRule]] = []
    for atom in atoms.by_signature("__rl_r", 6):
        i, sigma, head, positive, negative, bounds = atom.symbol.arguments
        plan = plans[i.number]
        pos = [decode(a) for a in positive.arguments]
        neg = [decode(a) for a in negative.arguments]
        if plan.choice:
            chosen = [
                decode(element_head)
                for _j, element_head, c_pos, c_neg in elements.get((i.number, sigma), [])
                if condition_holds(plan, c_pos, c_neg)
            ]
            low, up = (_bound(value, plan) for value in bounds.arguments)
            rule = GroundRule.choice_rule(chosen, pos, neg, low, up)
        elif not head.arguments:
            rule = GroundRule.constraint(pos, neg)
        else:
            rule = GroundRule.normal(decode(head.arguments[0]), pos, neg)
        indexed.append((i.number, rule))
        if len(indexed) > max_rules:
            raise GroundingLimitError(
                f"the ground program has more than {max_rules} rules; raise --max-ground-rules"
            )
    # Source order of the rules; within a rule, clingo's (deterministic) order of instances.
    indexed.sort(key=lambda item: item[0])
    rules = [rule for _index, rule in indexed]
    rules.extend(_consistency_constraints(rules))
    return rules


def _consistency_constraints(rules: list[GroundRule]) -> list[GroundRule]:
    """``:- p, -p.`` for every classically negated atom whose complement occurs."""
    atoms = {atom for rule in rules for atom in rule.atoms}
    constraints = []
    for atom in sorted(atoms):
        if atom.type == SymbolType.Function and atom.negative:
            complement = clingo.Function(atom.name, atom.arguments, True)
            if complement in atoms:
                constraints.append(GroundRule.constraint([complement, atom]))
    return constraints
