package io.github.qualmdp.export;

import io.github.qualmdp.qtree.QNode;

import java.util.ArrayList;
import java.util.List;

/**
 * The Q-tree's nested {@code <=} tests as code: functions that return a q-state's id, each at most
 * {@link #MAX_DEPTH} tests deep; a deeper subtree becomes a function of its own, called where it
 * hangs. So no function nests beyond what a compiler takes (Python allows 100 indents) or grows
 * past a Java method's 64 KiB of bytecode (2^10 leaves take about 16 KiB). Function 0 is the root.
 * A {@link Syntax} says how one language writes the parts.
 */
public final class TreeCode {
    /** Tests a function nests before a subtree becomes its own function. */
    public static final int MAX_DEPTH = 10;

    /** How a language writes the parts of the tests. */
    public interface Syntax {
        /** The line that opens function {@code fn}, which takes the state {@code x} and returns an int. */
        String open(int fn);

        /** The line that closes a function (empty when the language needs none). */
        String close();

        /** The line that opens {@code x[var] <= threshold}'s branch. */
        String ifLe(int var, String threshold);

        /** The line between the two branches. */
        String orElse();

        /** The line after the second branch (empty when none). */
        String endIf();

        /** The line that returns {@code expr}. */
        String ret(String expr);

        /** The call of function {@code fn} on the state. */
        String call(int fn);

        /** One level of indentation. */
        String indent();
    }

    /**
     * The syntax of a language of braces ({@code if (…) {}, } else {}, {@code return …;}, four-space
     * indentation), as C and Java share it: functions open with {@code signature.apply(fn)} and
     * are called as {@code prefix + fn + "(x)"}.
     */
    public record Braces(java.util.function.IntFunction<String> signature, String prefix) implements Syntax {
        @Override
        public String open(int fn) {
            return signature.apply(fn);
        }

        @Override
        public String close() {
            return "}";
        }

        @Override
        public String ifLe(int var, String threshold) {
            return "if (x[" + var + "] <= " + threshold + ") {";
        }

        @Override
        public String orElse() {
            return "} else {";
        }

        @Override
        public String endIf() {
            return "}";
        }

        @Override
        public String ret(String expr) {
            return "return " + expr + ";";
        }

        @Override
        public String call(int fn) {
            return prefix + fn + "(x)";
        }

        @Override
        public String indent() {
            return "    ";
        }
    }

    private TreeCode() {
    }

    /** The functions of the tree {@code root}, in order 0, 1, …, each as its lines joined by newlines. */
    public static List<String> functions(QNode root, Syntax syntax) {
        List<QNode> todo = new ArrayList<>(List.of(root));
        List<String> out = new ArrayList<>();
        for (int fn = 0; fn < todo.size(); fn++) {
            StringBuilder b = new StringBuilder();
            line(b, 0, syntax.open(fn), syntax);
            body(todo.get(fn), 1, 0, b, todo, syntax);
            line(b, 0, syntax.close(), syntax);
            out.add(b.toString());
        }
        return out;
    }

    private static void body(QNode n, int indent, int depth, StringBuilder b, List<QNode> todo, Syntax syntax) {
        if (n instanceof QNode.Leaf l) {
            line(b, indent, syntax.ret(Integer.toString(l.state().id())), syntax);
            return;
        }
        QNode.Split s = (QNode.Split) n;
        if (depth == MAX_DEPTH) {
            todo.add(s);
            line(b, indent, syntax.ret(syntax.call(todo.size() - 1)), syntax);
            return;
        }
        line(b, indent, syntax.ifLe(s.var(), Literals.decimal(s.threshold())), syntax);
        body(s.le(), indent + 1, depth + 1, b, todo, syntax);
        line(b, indent, syntax.orElse(), syntax);
        body(s.gt(), indent + 1, depth + 1, b, todo, syntax);
        line(b, indent, syntax.endIf(), syntax);
    }

    private static void line(StringBuilder b, int indent, String text, Syntax syntax) {
        if (!text.isEmpty()) {
            b.append(syntax.indent().repeat(indent)).append(text).append('\n');
        }
    }
}
