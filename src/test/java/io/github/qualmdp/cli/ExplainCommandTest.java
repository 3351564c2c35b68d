package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.learn.PolicyExplanation;
import io.github.qualmdp.qtree.QState;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeSet;

import org.junit.jupiter.api.Test;

/**
 * Issue 34, {@code explain}: the rules cover every q-state once, in order; a merged rule holds
 * q-states that all take its action in every kept state (checked on the compiled policy itself),
 * and its samples are theirs; {@code report.md} holds the same text.
 */
class ExplainCommandTest {
    @Test
    void rulesCoverEveryQStateOnceAndMergeOnlyOneAction() {
        int merged = 0;
        for (Path model : PolicyModels.all()) {
            ModelView view = ModelJson.readView(model);
            CompiledPolicy p = view.policy();
            List<QState> qs = view.qstates();
            int per = p.states() / qs.size();
            List<PolicyExplanation.Rule> rules = PolicyExplanation.rules(view);
            int next = 0;
            for (PolicyExplanation.Rule r : rules) {
                assertEquals(next, r.first(), model + ": " + r.text());
                next = r.last() + 1;
                int samples = 0;
                TreeSet<String> actions = new TreeSet<>();
                for (int q = r.first(); q <= r.last(); q++) {
                    samples += qs.get(q).count();
                    for (int s = q * per; s < (q + 1) * per; s++) {
                        if (p.solverAction(s) >= 0) {
                            actions.add(p.actionNames().get(p.solverAction(s)));
                        }
                    }
                }
                assertTrue(r.text().endsWith("; " + samples + (samples == 1 ? " sample" : " samples")), r.text());
                assertTrue(r.text().startsWith(qs.get(r.first()).name()), r.text());
                if (r.last() > r.first()) {
                    merged++;
                    assertEquals(1, actions.size(), "a merged rule has one action: " + r.text());
                    assertTrue(r.text().contains("**" + actions.first() + "**"), r.text());
                }
            }
            assertEquals(qs.size(), next, model + ": every q-state in one rule");
            CliHarness.Result out = CliHarness.run("explain", "--model", model.toString());
            assertEquals(0, out.status(), out.err());
            assertEquals(rules.size(), out.out().lines().count());
        }
        assertTrue(merged > 0, "the refined and grid models have neighbours that share an action");
    }

    @Test
    void reportMdHoldsTheSameText() throws IOException {
        Path model = PolicyModels.robot();
        String report = Files.readString(model.resolveSibling("report.md"));
        String explained = CliHarness.run("explain", "--model", model.toString()).out();
        assertTrue(report.contains("## Policy (qualitative model)\n\n"), report);
        assertTrue(report.contains(explained), "report.md:\n" + report + "\nexplain:\n" + explained);
    }

    @Test
    void aMissingModelIsOneLine() {
        CliHarness.Result r = CliHarness.run("explain", "--model", "no-such-model.json");
        ActCommandTest.assertOneLine(r, "no-such-model.json", "no such model file");
    }
}
