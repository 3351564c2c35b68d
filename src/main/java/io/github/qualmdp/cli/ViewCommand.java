package io.github.qualmdp.cli;

import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunStatus;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.viewer.ViewerApp;

import java.awt.GraphicsEnvironment;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp view [RUN_DIR | SCENARIO]}: opens the Swing viewer on a run folder, or on a
 * scenario (its run in {@code output/<scenario>/}, if any). Without a display it prints why and
 * exits with status 2.
 */
@Command(name = "view", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Opens the viewer: the figures of a run folder as tabs, a scenario picker and a run panel.",
            "Needs a display (under Xvfb: scripts/view-under-xvfb.sh)."})
public final class ViewCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "RUN_DIR|SCENARIO",
            description = "A run folder, or a scenario file or bundled name (default: none picked).")
    String target;

    /** Null when a window can be opened, else the display named in {@code DISPLAY} (or "(none)"). */
    static String reachable() {
        try {
            java.awt.GraphicsDevice[] screens = GraphicsEnvironment.getLocalGraphicsEnvironment().getScreenDevices();
            java.awt.Toolkit.getDefaultToolkit().getScreenSize();
            return screens.length > 0 ? null : display();
        } catch (java.awt.AWTError | java.awt.HeadlessException | InternalError | UnsatisfiedLinkError e) {
            return display();
        }
    }

    private static String display() {
        String d = System.getenv("DISPLAY");
        return d == null || d.isEmpty() ? "(none)" : "'" + d + "'";
    }

    @Override
    public Integer call() throws InterruptedException {
        if (GraphicsEnvironment.isHeadless()) {
            spec.commandLine().getErr().println("qualmdp view: no display (headless Java): set DISPLAY, or run "
                    + "under Xvfb (scripts/view-under-xvfb.sh); 'qualmdp run' writes every figure as PNG into the run "
                    + "folder without a display");
            return Cli.BAD_INPUT;
        }
        String display = reachable();
        if (display != null) {
            spec.commandLine().getErr().println("qualmdp view: cannot open the display " + display
                    + " (is an X server running there?); under Xvfb: scripts/view-under-xvfb.sh");
            return Cli.BAD_INPUT;
        }
        Path dir = null;
        String scenario = null;
        if (target != null) {
            Path p = Path.of(target);
            if (Files.isDirectory(p)) {
                dir = p;
            } else {
                Scenario s = Scenarios.load(target);
                scenario = target;
                if (RunStatus.status(RunLayout.defaultFolder(s.name())).ours()) {
                    dir = RunLayout.defaultFolder(s.name());
                }
            }
        }
        ViewerApp.showAndWait(dir, scenario);
        return 0;
    }
}
