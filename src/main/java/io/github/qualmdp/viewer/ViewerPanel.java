package io.github.qualmdp.viewer;

import io.github.qualmdp.chart.Figure;
import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.chart.RunData;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunStatus;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;

import java.awt.BorderLayout;
import java.awt.Font;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;

import javax.swing.BorderFactory;
import javax.swing.ImageIcon;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTabbedPane;
import javax.swing.SwingConstants;
import javax.swing.SwingWorker;

import org.jfree.chart.ChartMouseEvent;
import org.jfree.chart.ChartMouseListener;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.plot.XYPlot;

/**
 * The viewer's content: a scenario picker and folder chooser, the figures of a run folder as
 * tabs (charts as {@link ChartPanel}s, the reward tree as a scrollable image), a status line that
 * describes the point under the cursor ({@link HoverInfo}), a PNG export of the shown figure, and
 * the {@link RunPanel}, which runs {@code qualmdp run} off the event thread. Problems (no run in a folder, a corrupt model file, a failed
 * run) go to the {@link ErrorSink} as a plain message; the panel stays usable. Can be built
 * headless (no frame); {@link #openNow} loads on the calling thread.
 */
public final class ViewerPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    private final transient ErrorSink errors;
    private final JTabbedPane tabs = new JTabbedPane();
    private final JLabel status = new JLabel(" ");
    private final JComboBox<String> scenarios = new JComboBox<>();
    private final RunPanel runPanel;
    private final transient List<Figure> figures = new ArrayList<>();
    private transient RunData current;
    private boolean updatingPicker;

    /** A panel that reports problems to {@code errors}. */
    public ViewerPanel(ErrorSink errors) {
        super(new BorderLayout());
        this.errors = errors;
        this.runPanel = new RunPanel(errors, this::request, this::open);
        for (String n : Scenarios.bundledNames()) {
            scenarios.addItem(n);
        }
        scenarios.setSelectedIndex(-1);
        scenarios.addActionListener(e -> {
            if (!updatingPicker) {
                pick((String) scenarios.getSelectedItem());
            }
        });
        JButton openButton = new JButton("Open run folder…");
        openButton.addActionListener(e -> chooseFolder());
        JButton export = new JButton("Export PNG…");
        export.addActionListener(e -> exportCurrent());
        JPanel top = new JPanel();
        top.add(new JLabel("Scenario:"));
        top.add(scenarios);
        top.add(openButton);
        top.add(export);
        add(top, BorderLayout.NORTH);
        add(tabs, BorderLayout.CENTER);
        status.setFont(status.getFont().deriveFont(Font.PLAIN, 12f));
        status.setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
        add(status, BorderLayout.SOUTH);
        add(runPanel, BorderLayout.EAST);
        showMessage("Pick a scenario or open a run folder.");
    }

    /** The figures shown, in tab order. */
    public List<Figure> figures() {
        return List.copyOf(figures);
    }

    /** The run shown, or null. */
    public RunData current() {
        return current;
    }

    /** The tabs. */
    public JTabbedPane tabs() {
        return tabs;
    }

    /** The status line. */
    public String statusText() {
        return status.getText();
    }

    /** The figures of {@code dir}: a run folder's, or a compare folder's ({@code table.csv}); reads files only. */
    public static Loaded load(Path dir) {
        RunStatus.Status st = RunStatus.status(dir);
        if (st.state() == RunStatus.State.INCOMPLETE) {
            throw new InvalidInputException(st.detail());
        }
        if (Files.isRegularFile(dir.resolve(RunLayout.TABLE_CSV)) && !Files.isRegularFile(dir.resolve(RunLayout.MODEL))) {
            return new Loaded(dir, null, Figures.comparisonFigures(dir.resolve(RunLayout.TABLE_CSV)));
        }
        RunData r = RunData.load(dir);
        return new Loaded(dir, r, Figures.runFigures(r));
    }

    /** What {@link #load} read: the folder, its run (null for a comparison) and its figures. */
    public record Loaded(Path dir, RunData run, List<Figure> figures) {
    }

    /** Loads and shows {@code dir} on the calling thread; on a problem reports it and returns false. */
    public boolean openNow(Path dir) {
        try {
            show(load(dir));
            return true;
        } catch (RuntimeException e) {
            report(dir, e);
            return false;
        }
    }

    /** Loads {@code dir} off the event thread, then shows it (or reports the problem). */
    public void open(Path dir) {
        showMessage("Loading " + dir + " …");
        new SwingWorker<Loaded, Void>() {
            @Override
            protected Loaded doInBackground() {
                return load(dir);
            }

            @Override
            protected void done() {
                try {
                    show(get());
                } catch (ExecutionException e) {
                    report(dir, e.getCause());
                    showMessage("Nothing to show for " + dir + ".");
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    private void report(Path dir, Throwable t) {
        String msg = t instanceof InvalidInputException ? t.getMessage()
                : "Cannot read " + dir + ": " + t;
        errors.show("Cannot open " + dir.getFileName(), msg);
    }

    /** Shows loaded figures as tabs. */
    public void show(Loaded l) {
        tabs.removeAll();
        figures.clear();
        figures.addAll(l.figures());
        current = l.run();
        if (current != null && current.scenario() != null) {
            select(current.scenario().name());
            runPanel.exploration(current.scenario().exploration().seed(),
                    current.scenario().exploration().transitions());
        } else if (current != null) {
            select(null);
        }
        for (Figure f : l.figures()) {
            tabs.addTab(f.label(), component(f));
        }
        status.setText(l.dir() + (current == null ? "" : "  —  hover over a figure for the point's q-state, "
                + "sensors, action and value"));
    }

    /** Shows {@code name} in the scenario picker (added when not bundled; null: none) without opening it. */
    private void select(String name) {
        updatingPicker = true;
        try {
            if (name == null) {
                scenarios.setSelectedIndex(-1);
                return;
            }
            boolean found = false;
            for (int i = 0; i < scenarios.getItemCount(); i++) {
                found |= scenarios.getItemAt(i).equals(name);
            }
            if (!found) {
                scenarios.addItem(name);
            }
            scenarios.setSelectedItem(name);
        } finally {
            updatingPicker = false;
        }
    }

    /** The scenario the picker shows, or null. */
    public String pickedScenario() {
        return (String) scenarios.getSelectedItem();
    }

    private JComponent component(Figure f) {
        if (f.chart() == null) {
            JScrollPane sp = new JScrollPane(new JLabel(new ImageIcon(f.image())));
            sp.getVerticalScrollBar().setUnitIncrement(16);
            sp.getHorizontalScrollBar().setUnitIncrement(16);
            return sp;
        }
        ChartPanel cp = new ChartPanel(f.chart(), 800, 800, 200, 200, 4000, 4000, true, true, true, true, true, true);
        if (current != null && f.chart().getPlot() instanceof XYPlot) {
            cp.addChartMouseListener(new ChartMouseListener() {
                @Override
                public void chartMouseClicked(ChartMouseEvent e) {
                }

                @Override
                public void chartMouseMoved(ChartMouseEvent e) {
                    status.setText(describe(cp, f.model(), e.getTrigger()));
                }
            });
        }
        return cp;
    }

    private String describe(ChartPanel cp, ModelView m, MouseEvent e) {
        XYPlot p = (XYPlot) cp.getChart().getPlot();
        Rectangle2D area = cp.getScreenDataArea();
        Point2D pt = e.getPoint();
        if (area == null || !area.contains(pt)) {
            return " ";
        }
        double x = p.getDomainAxis().java2DToValue(pt.getX(), area, p.getDomainAxisEdge());
        double y = p.getRangeAxis().java2DToValue(pt.getY(), area, p.getRangeAxisEdge());
        return HoverInfo.describe(current, m, x, y);
    }

    private void showMessage(String text) {
        tabs.removeAll();
        figures.clear();
        current = null;
        JLabel l = new JLabel(text, SwingConstants.CENTER);
        l.setFont(l.getFont().deriveFont(15f));
        tabs.addTab("Viewer", l);
    }

    /** The default output folder of a scenario, as {@code qualmdp run} uses it. */
    static Path defaultOut(String scenarioName) {
        return RunLayout.defaultFolder(scenarioName);
    }

    /** Selects scenario {@code name}: opens its run in {@code output/<name>/} if there is one. */
    public void pick(String name) {
        if (name == null) {
            return;
        }
        Scenario s;
        try {
            s = Scenarios.load(name);
        } catch (RuntimeException e) {
            errors.show("Cannot load scenario", e.getMessage());
            return;
        }
        select(s.name());
        runPanel.exploration(s.exploration().seed(), s.exploration().transitions());
        Path dir = defaultOut(s.name());
        if (RunStatus.status(dir).ours()) {
            open(dir);
        } else {
            showMessage("No run of " + s.name() + " yet (looked in " + dir + "): press Run.");
        }
    }

    private void chooseFolder() {
        JFileChooser fc = new JFileChooser(Path.of("output").toFile());
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            open(fc.getSelectedFile().toPath());
        }
    }

    private void exportCurrent() {
        int i = tabs.getSelectedIndex();
        if (i < 0 || i >= figures.size()) {
            errors.show("Export PNG", "No figure is shown.");
            return;
        }
        Figure f = figures.get(i);
        JFileChooser fc = new JFileChooser();
        fc.setSelectedFile(new java.io.File(f.file()));
        if (fc.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            Path file = fc.getSelectedFile().toPath();
            // the dialog's own --force: a file that exists is replaced only when the user says so
            boolean replace = Files.exists(file, java.nio.file.LinkOption.NOFOLLOW_LINKS)
                    && javax.swing.JOptionPane.showConfirmDialog(this, file + " exists. Replace it?", "Export PNG",
                    javax.swing.JOptionPane.YES_NO_OPTION) == javax.swing.JOptionPane.YES_OPTION;
            export(f, file, replace);
        }
    }

    /** Writes figure {@code f} as PNG to a new {@code file}; reports a failure (an existing file among them). */
    public void export(Figure f, Path file) {
        export(f, file, false);
    }

    /** Writes figure {@code f} as PNG to {@code file}, an existing one only when {@code replace}; reports a failure. */
    public void export(Figure f, Path file, boolean replace) {
        if (!replace && Files.exists(file, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
            errors.show("Export PNG", file + ": exists; choose another name, or confirm that it is to be replaced");
            return;
        }
        try {
            java.awt.image.BufferedImage image = f.render(Figures.SIZE).image();
            io.github.qualmdp.files.OutputFiles.write(file, replace,
                    out -> io.github.qualmdp.chart.PngWriter.write(image, out));
            status.setText("wrote " + file);
        } catch (RuntimeException e) {
            errors.show("Export PNG", "Cannot write " + file + ": " + e.getMessage());
        }
    }

    /** The request the run panel's fields describe, for the picked scenario. */
    public RunRequest request() {
        String name = (String) scenarios.getSelectedItem();
        if (name == null) {
            throw new IllegalStateException("pick a scenario first (a log's folder has none: learn it again with "
                    + "'qualmdp learn')");
        }
        String scenario = name;
        boolean same = current != null && current.scenario() != null && current.scenario().name().equals(name);
        if (same && !Scenarios.bundledNames().contains(name)) {
            scenario = current.dir().resolve(RunLayout.SCENARIO).toString();
        }
        Path out = same ? current.dir() : defaultOut(name);
        if (Files.isDirectory(out) && !RunStatus.status(out).ours()) {
            // a folder qualmdp cannot prove its own is never written into: a fresh one instead, or,
            // when none can be made, the run refuses the folder and says why
            try (var s = Files.list(out)) {
                if (s.findAny().isPresent()) {
                    out = Files.createTempDirectory("qualmdp-" + name + "-");
                }
            } catch (IOException e) {
                // keep out: the run's own check names the folder and what it found
            }
        }
        return runPanel.request(scenario, out);
    }

}
