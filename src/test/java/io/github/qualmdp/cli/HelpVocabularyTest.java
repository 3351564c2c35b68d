package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bench.BenchMain;
import io.github.qualmdp.scenario.Scenarios;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;

import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Model.PositionalParamSpec;

/**
 * Issue 14, "one vocabulary": every command's {@code --help} runs; no help text states by hand a
 * default that the code does not have; one idea has one option name across all commands; a name
 * means the same kind of value everywhere; a scenario is always the positional SCENARIO and its
 * description names every bundled scenario; no option shows picocli's raw field label.
 */
class HelpVocabularyTest {
    /** Names that an earlier version used for an idea that now has another one (issue 14). */
    static final Map<String, String> RETIRED = Map.of(
            "--gamma", "--discount",
            "--repetitions", "--repeat",
            "--repeats", "--repeat",
            "--episodes", "--eval-episodes",
            "--scenario", "the positional SCENARIO");

    /** A literal default: one token (a number, a word, a path) up to the closing parenthesis or a semicolon. */
    static final Pattern DEFAULT = Pattern.compile("default:\\s*([^\\s);,]+)\\s*[);.]");

    static List<CommandLine> all(CommandLine c) {
        List<CommandLine> out = new ArrayList<>(List.of(c));
        for (CommandLine s : c.getSubcommands().values()) {
            out.addAll(all(s));
        }
        return out;
    }

    /** Every command a user or a developer runs: qualmdp's and the benchmarks' ({@link BenchMain}). */
    static List<CommandLine> everyCommand() {
        List<CommandLine> out = new ArrayList<>(all(Cli.commandLine()));
        out.addAll(all(BenchMain.commandLine()));
        return out;
    }

    /** {@code c --help}, run through the entry point that holds {@code c}. */
    static CliHarness.Result help(CommandLine c) {
        List<String> args = new ArrayList<>(List.of(name(c).split(" ")));
        String root = args.remove(0);
        args.add("--help");
        CommandLine entry = root.equals(BenchMain.commandLine().getCommandName()) ? BenchMain.commandLine()
                : Cli.commandLine();
        return CliHarness.run(entry, args.toArray(String[]::new));
    }

    static String name(CommandLine c) {
        return c.getCommandSpec().qualifiedName();
    }

    @Test
    void everyHelpRunsAndStatesNoDefaultTheCodeDoesNotHave() {
        List<String> problems = new ArrayList<>();
        int checked = 0;
        for (CommandLine c : everyCommand()) {
            CliHarness.Result r = help(c);
            assertEquals(0, r.status(), name(c) + " --help: " + r.err());
            assertTrue(r.out().contains("Usage:"), name(c) + " --help prints its usage");
            assertTrue(!r.out().contains("${DEFAULT-VALUE}") && !r.out().contains("%n"), r.out());
            CommandSpec spec = c.getCommandSpec();
            List<ArgSpec> specs = new ArrayList<>(spec.options());
            specs.addAll(spec.positionalParameters());
            for (ArgSpec a : specs) {
                String raw = String.join(" ", a.description());
                Matcher m = DEFAULT.matcher(raw);
                while (m.find()) {
                    String stated = m.group(1);
                    if (stated.equals("${DEFAULT-VALUE}")) {
                        checked++;
                        continue;
                    }
                    Object code = a.defaultValue() != null ? a.defaultValue() : a.initialValue();
                    String codeText = code == null ? null : code instanceof Object[] arr ? String.join(",",
                            java.util.Arrays.stream(arr).map(String::valueOf).toList()) : String.valueOf(code);
                    if (!stated.equals(codeText)) {
                        problems.add(name(c) + " " + label(a) + ": help says 'default: " + stated + "', the code's "
                                + "default is " + codeText + " (use ${DEFAULT-VALUE})");
                    }
                    checked++;
                }
                // what the user reads: the rendered default equals the value picocli would use
                String shown = String.join(" ", a.renderedDescription());
                if (raw.contains("${DEFAULT-VALUE}")) {
                    Object code = a.defaultValue() != null ? a.defaultValue() : a.initialValue();
                    assertTrue(code != null && shown.replaceAll("\\s+", " ").contains(String.valueOf(
                            code instanceof Object[] arr ? String.join(",", java.util.Arrays.stream(arr)
                                    .map(String::valueOf).toList()) : code)), name(c) + " " + label(a) + ": " + shown);
                }
            }
        }
        assertTrue(problems.isEmpty(), String.join("\n", problems));
        assertTrue(checked > 30, "checked " + checked + " stated defaults");
    }

    @Test
    void aLogUserReadsTheDefaultsAsTheyAreTypedAndTheGridCellInTheLogsUnits() {
        String learn = CliHarness.run("learn", "--help").out().replaceAll("\\s+", " ");
        assertTrue(learn.contains("much better (default: t)."), learn); // the enum's name T is not what one types
        assertTrue(learn.contains("in the units of the log's numeric variables"), learn);
        String explore = CliHarness.run("explore", "--help").out();
        String footer = explore.substring(explore.indexOf("Bundled scenarios:"), explore.indexOf("Example:"));
        for (String name : io.github.qualmdp.scenario.Scenarios.bundledNames()) {
            assertTrue(footer.contains(name), name + " not in: " + footer);
        }
    }

    static String label(ArgSpec a) {
        return a instanceof OptionSpec o ? o.longestName() : ((PositionalParamSpec) a).paramLabel();
    }

    @Test
    void oneNameForOneIdeaAndOneIdeaForOneName() {
        Map<String, String> kinds = new LinkedHashMap<>();
        Map<String, String> where = new LinkedHashMap<>();
        List<String> problems = new ArrayList<>();
        for (CommandLine c : everyCommand()) {
            for (OptionSpec o : c.getCommandSpec().options()) {
                for (String n : o.names()) {
                    if (RETIRED.containsKey(n)) {
                        problems.add(name(c) + " " + n + ": the idea is called " + RETIRED.get(n));
                    }
                }
                if (o.usageHelp() || o.versionHelp()) {
                    continue;
                }
                String n = o.longestName();
                // the kind of value: a flag, or the element type (a list of N is still N)
                String kind = (o.arity().max() == 0 ? "flag" : o.type().getSimpleName().replace("[]", ""))
                        .replace("Integer", "int").replace("Double", "double").replace("Long", "long");
                if (n.equals(GridCellFlag.NAME) && name(c).equals("qualmdp learn") && kind.equals("String")) {
                    // learn's --grid-cell takes the same SIZE as everywhere, or a size per variable (VAR=SIZE,…)
                    kind = "double";
                }
                String seen = kinds.putIfAbsent(n, kind);
                if (seen != null && !seen.equals(kind)) {
                    problems.add(n + " is " + seen + " in " + where.get(n) + " but " + kind + " in " + name(c));
                }
                where.putIfAbsent(n, name(c));
                if (o.arity().max() > 0) {
                    assertTrue(!o.paramLabel().startsWith("<"), name(c) + " " + n + " shows picocli's raw label "
                            + o.paramLabel());
                }
                if (o.paramLabel().contains("SCENARIO")) {
                    problems.add(name(c) + " " + n + ": a scenario is the positional SCENARIO, not an option");
                }
            }
            for (PositionalParamSpec p : c.getCommandSpec().positionalParameters()) {
                if (p.paramLabel().equals("SCENARIO") && !String.join(" ", p.description()).startsWith("Use")) {
                    String d = String.join(" ", p.renderedDescription());
                    for (String b : Scenarios.bundledNames()) {
                        assertTrue(d.contains(b), name(c) + " SCENARIO's help names " + b + ": " + d);
                    }
                }
            }
        }
        assertTrue(problems.isEmpty(), String.join("\n", problems));
        // the ideas the issue names have one name each, on every command that has them
        for (String cmd : List.of("run", "compare", "evaluate", "learn")) {
            assertTrue(Cli.commandLine().getSubcommands().get(cmd).getCommandSpec().findOption("--discount") != null,
                    cmd + " has --discount");
        }
        for (String cmd : List.of("run", "learn", "evaluate", "compare")) {
            CommandSpec s = Cli.commandLine().getSubcommands().get(cmd).getCommandSpec();
            assertTrue(s.findOption("--json") != null && s.findOption("--quiet") != null, cmd + " has --json, --quiet");
        }
        assertTrue(BenchMain.commandLine().getSubcommands().get("vi").getCommandSpec()
                .findOption("--discount") != null, "bench vi's discount is --discount");
    }
}
