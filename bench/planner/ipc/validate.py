#!/usr/bin/env python3
"""An independent plan validator for PDDL: STRIPS, typing, negative and
equality preconditions, ADL conditions (or, imply, forall, exists), universal
and conditional effects, derived predicates (:derived, stratified, as the least
fixpoint after every step), and action costs ((increase (total-cost) N) with N a
number or a function of the action's terms from :init).

It reads the original domain and problem files itself and shares nothing with
btforge, so a plan it accepts was not judged by the executor that produced it.
Semantics follow PDDL 2.1 sequential plans as VAL applies them: every
condition (precondition and effect conditions) is evaluated in the state
before the step, deletes are applied before adds.

    validate.py DOMAIN PROBLEM PLAN   -> prints 'valid length=L cost=C' (exit 0)
                                         or 'invalid: reason' (exit 1)
"""
import re
import sys


class PddlError(Exception):
    pass


def tokenize(text):
    text = re.sub(r";[^\n]*", " ", text)
    # A variable starts a token of its own: zenotravel writes (aircraft?a).
    return re.findall(r"\(|\)|\?[^\s()?]*|[^\s()?]+", text.lower())


def parse_sexp(text):
    tokens = tokenize(text)
    stack = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) < 2:
                raise PddlError("unbalanced ')'")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok)
    if len(stack) != 1 or len(stack[0]) != 1:
        raise PddlError("unbalanced parentheses")
    return stack[0][0]


def typed_list(items):
    """[a b - t c - u d] -> [(a, [t]), (b, [t]), (c, [u]), (d, ['object'])]."""
    out, pending, i = [], [], 0
    while i < len(items):
        tok = items[i]
        if tok == "-":
            if i + 1 >= len(items):
                raise PddlError("'-' without a type")
            typ = items[i + 1]
            types = typ[1:] if isinstance(typ, list) and typ and typ[0] == "either" else [typ]
            out.extend((name, types) for name in pending)
            pending = []
            i += 2
        else:
            pending.append(tok)
            i += 1
    out.extend((name, ["object"]) for name in pending)
    return out


class Task:
    def __init__(self, domain_text, problem_text):
        dom = parse_sexp(domain_text)
        prob = parse_sexp(problem_text)
        if dom[0] != "define" or prob[0] != "define":
            raise PddlError("not a PDDL define")
        self.parents = {"object": set()}
        self.objects = {}  # name -> set of declared types
        self.actions = {}
        self.requirements = set()
        self.derived = []
        for sec in dom[2:]:
            key = sec[0]
            if key == ":requirements":
                self.requirements.update(sec[1:])
            elif key == ":types":
                for name, types in typed_list(sec[1:]):
                    self.parents.setdefault(name, set()).update(types)
                    for t in types:
                        self.parents.setdefault(t, set())
            elif key == ":constants":
                for name, types in typed_list(sec[1:]):
                    self.objects.setdefault(name, set()).update(types)
            elif key == ":action":
                name = sec[1]
                fields = {sec[i]: sec[i + 1] for i in range(2, len(sec) - 1, 2)}
                params = typed_list(fields.get(":parameters", []))
                self.actions[name] = (params, fields.get(":precondition", []),
                                      fields.get(":effect", []))
            elif key == ":derived":
                self.derived.append(sec)
        self.derived_names = {sec[1][0] for sec in self.derived}
        self.strata = self.stratify()
        self.init = set()
        self.fluents = {}
        self.goal = ["and"]
        self.metric = None
        for sec in prob[2:]:
            key = sec[0]
            if key == ":objects":
                for name, types in typed_list(sec[1:]):
                    self.objects.setdefault(name, set()).update(types)
            elif key == ":init":
                for fact in sec[1:]:
                    if fact[0] == "=":
                        self.fluents[tuple(fact[1])] = float(fact[2])
                    else:
                        self.init.add(tuple(fact))
            elif key == ":goal":
                self.goal = sec[1]
            elif key == ":metric":
                self.metric = sec[1:]
        # Costs count only where the problem asks to minimise them, as planners do.
        self.costed = bool(self.metric) and self.metric[0] == "minimize"
        self._supertypes = {}

    def stratify(self):
        """Derived predicate -> stratum: at least each derived predicate its rule uses, one more
        under a negation (an odd number of nots and imply antecedents)."""
        def uses(f, negative, out):
            if not isinstance(f, list) or not f:
                return
            op = f[0]
            if op == "not":
                uses(f[1], not negative, out)
            elif op == "imply":
                uses(f[1], not negative, out)
                uses(f[2], negative, out)
            elif op in ("forall", "exists"):
                uses(f[2], negative, out)
            elif op in ("and", "or"):
                for g in f[1:]:
                    uses(g, negative, out)
            elif op in self.derived_names:
                out.append((op, negative))
        level = {name: 0 for name in self.derived_names}
        changed = True
        while changed:
            changed = False
            for sec in self.derived:
                used = []
                uses(sec[2], False, used)
                head = sec[1][0]
                for q, negative in used:
                    need = level[q] + (1 if negative else 0)
                    if level[head] < need:
                        level[head] = need
                        changed = True
                if level[head] > len(self.derived):
                    raise PddlError("derived predicates are not stratifiable")
        return level

    def closure(self, state):
        """`state`'s basic atoms with every derived atom of the rules' least fixpoint, stratum
        by stratum."""
        if not self.derived:
            return state
        out = {a for a in state if a[0] not in self.derived_names}
        for k in sorted(set(self.strata.values())):
            rules = [sec for sec in self.derived if self.strata[sec[1][0]] == k]
            changed = True
            while changed:
                changed = False
                for sec in rules:
                    head = sec[1]
                    variables = typed_list(head[1:])
                    bindings = [{}]
                    for var, types in variables:
                        bindings = [dict(b, **{var: o}) for b in bindings for o in self.objects_of(types)]
                    for b in bindings:
                        atom = tuple([head[0]] + [subst(v, b) for v, _ in variables])
                        if atom not in out and holds(self, sec[2], out, b):
                            out.add(atom)
                            changed = True
        return out

    def supertypes(self, typ):
        if typ not in self._supertypes:
            seen, todo = set(), [typ]
            while todo:
                t = todo.pop()
                if t in seen:
                    continue
                seen.add(t)
                todo.extend(self.parents.get(t, ()))
            seen.add("object")
            self._supertypes[typ] = seen
        return self._supertypes[typ]

    def is_a(self, obj, types):
        if obj not in self.objects:
            return False
        have = set()
        for t in self.objects[obj]:
            have |= self.supertypes(t)
        return any(t in have for t in types)

    def objects_of(self, types):
        return [o for o in sorted(self.objects) if self.is_a(o, types)]


def subst(term, binding):
    return binding.get(term, term)


def holds(task, cond, state, binding):
    if not cond:
        return True
    op = cond[0]
    if op == "and":
        return all(holds(task, c, state, binding) for c in cond[1:])
    if op == "or":
        return any(holds(task, c, state, binding) for c in cond[1:])
    if op == "not":
        return not holds(task, cond[1], state, binding)
    if op == "imply":
        return (not holds(task, cond[1], state, binding)) or holds(task, cond[2], state, binding)
    if op in ("forall", "exists"):
        variables = typed_list(cond[1])
        bindings = [dict(binding)]
        for var, types in variables:
            bindings = [dict(b, **{var: o}) for b in bindings for o in task.objects_of(types)]
        results = (holds(task, cond[2], state, b) for b in bindings)
        return all(results) if op == "forall" else any(results)
    if op == "=":
        return subst(cond[1], binding) == subst(cond[2], binding)
    return tuple(subst(t, binding) for t in cond) in state


def number(task, expr, binding):
    if isinstance(expr, list):
        key = tuple(subst(t, binding) for t in expr)
        if key not in task.fluents:
            raise PddlError("function value %s is not in :init" % " ".join(key))
        return task.fluents[key]
    return float(expr)


def collect(task, eff, state, binding, adds, dels, cost):
    if not eff:
        return cost
    op = eff[0]
    if op == "and":
        for e in eff[1:]:
            cost = collect(task, e, state, binding, adds, dels, cost)
        return cost
    if op == "not":
        dels.add(tuple(subst(t, binding) for t in eff[1]))
        return cost
    if op == "forall":
        bindings = [dict(binding)]
        for var, types in typed_list(eff[1]):
            bindings = [dict(b, **{var: o}) for b in bindings for o in task.objects_of(types)]
        for b in bindings:
            cost = collect(task, eff[2], state, b, adds, dels, cost)
        return cost
    if op == "when":
        if holds(task, eff[1], state, binding):
            cost = collect(task, eff[2], state, binding, adds, dels, cost)
        return cost
    if op == "increase":
        if eff[1] == ["total-cost"]:
            return cost + number(task, eff[2], binding)
        raise PddlError("numeric effect on %s is not supported" % eff[1])
    if op in ("decrease", "assign", "scale-up", "scale-down"):
        raise PddlError("numeric effect '%s' is not supported" % op)
    adds.add(tuple(subst(t, binding) for t in eff))
    return cost


def read_plan(text):
    steps = []
    for line in text.lower().splitlines():
        line = line.split(";", 1)[0].strip()
        if not line:
            continue
        m = re.fullmatch(r"\(\s*([^()]*?)\s*\)", line)
        if not m:
            raise PddlError("plan line is not '(action args)': %r" % line)
        steps.append(m.group(1).split())
    return steps


def validate(domain_text, problem_text, plan_text):
    """Returns (valid, message, length, cost)."""
    try:
        task = Task(domain_text, problem_text)
        steps = read_plan(plan_text)
        state = task.closure(set(task.init))
        total = 0.0
        for i, step in enumerate(steps, 1):
            name, args = step[0], step[1:]
            if name not in task.actions:
                return False, "step %d: unknown action %s" % (i, name), len(steps), None
            params, pre, eff = task.actions[name]
            if len(params) != len(args):
                return False, "step %d: %s takes %d arguments" % (i, name, len(params)), len(steps), None
            binding = {}
            for (var, types), arg in zip(params, args):
                if not task.is_a(arg, types):
                    return False, "step %d: %s is not of type %s" % (i, arg, types), len(steps), None
                binding[var] = arg
            if not holds(task, pre, state, binding):
                return False, "step %d: precondition of (%s) fails" % (i, " ".join(step)), len(steps), None
            adds, dels = set(), set()
            cost = collect(task, eff, state, binding, adds, dels, 0.0)
            state = task.closure((state - dels) | adds)
            total += cost if task.costed else 1.0
        if not holds(task, task.goal, state, {}):
            return False, "goal does not hold after %d steps" % len(steps), len(steps), None
        if total == int(total):
            total = int(total)
        return True, "valid", len(steps), total
    except (PddlError, IndexError, ValueError, KeyError) as err:
        return False, "cannot validate: %s" % err, None, None


def main(argv):
    if len(argv) != 4:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    texts = [open(p, encoding="utf-8", errors="replace").read() for p in argv[1:]]
    ok, msg, length, cost = validate(*texts)
    print("valid length=%d cost=%s" % (length, cost) if ok else "invalid: " + msg)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
