package io.github.qualmdp.viewer;

import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import java.util.function.Supplier;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingConstants;
import javax.swing.SwingWorker;

/**
 * The viewer's run panel: the exploration seed and size, J48's least leaf and K2's parents and
 * score, and a Run button that runs {@code qualmdp run} off the event thread ({@link PipelineRun})
 * with a progress bar, the child's last line and a Cancel button; a finished run's folder is opened
 * in the viewer, a failed one's last lines go to the {@link ErrorSink}.
 */
final class RunPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    private final transient ErrorSink errors;
    private final transient Supplier<RunRequest> request;
    private final transient Consumer<Path> open;
    private final SpinnerNumberModel seed = new SpinnerNumberModel(1L, 0L, Long.MAX_VALUE, 1L);
    private final SpinnerNumberModel transitions = new SpinnerNumberModel(20000, 1, 10_000_000, 1000);
    private final SpinnerNumberModel minLeaf = new SpinnerNumberModel(2, 1, 100_000, 1);
    private final SpinnerNumberModel maxParents = new SpinnerNumberModel(3, 0, 10, 1);
    private final JComboBox<String> score = new JComboBox<>(new String[] {"ch", "dirichlet", "bdeu"});
    private final JButton run = new JButton("Run");
    private final JButton cancel = new JButton("Cancel");
    private final JProgressBar progress = new JProgressBar();
    private final JLabel runStatus = new JLabel(" ");
    private transient PipelineRun running;
    private transient SwingWorker<Integer, String> worker;

    /**
     * A panel whose Run asks {@code request} what to run, and hands the folder of a finished run to
     * {@code open}; problems go to {@code errors}.
     */
    RunPanel(ErrorSink errors, Supplier<RunRequest> request, Consumer<Path> open) {
        super(new GridBagLayout());
        this.errors = errors;
        this.request = request;
        this.open = open;
        JPanel p = this;
        p.setBorder(BorderFactory.createTitledBorder("Run the pipeline"));
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(3, 4, 3, 4);
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        Object[][] rows = {{"Seed", new JSpinner(seed)}, {"Transitions", new JSpinner(transitions)},
            {"J48 min leaf", new JSpinner(minLeaf)}, {"K2 max parents", new JSpinner(maxParents)},
            {"K2 score", score}};
        int y = 0;
        for (Object[] r : rows) {
            if (r[1] instanceof JSpinner sp && sp.getEditor() instanceof JSpinner.DefaultEditor ed) {
                ed.getTextField().setColumns(8);
            }
            c.gridx = 0;
            c.gridy = y;
            p.add(new JLabel((String) r[0]), c);
            c.gridx = 1;
            p.add((JComponent) r[1], c);
            y++;
        }
        run.addActionListener(e -> startRun());
        cancel.addActionListener(e -> cancelRun());
        cancel.setEnabled(false);
        c.gridx = 0;
        c.gridy = y++;
        p.add(run, c);
        c.gridx = 1;
        p.add(cancel, c);
        c.gridx = 0;
        c.gridy = y++;
        c.gridwidth = 2;
        progress.setStringPainted(true);
        progress.setString("idle");
        p.add(progress, c);
        c.gridy = y++;
        runStatus.setPreferredSize(new Dimension(220, 40));
        runStatus.setVerticalAlignment(SwingConstants.TOP);
        p.add(runStatus, c);
        c.gridy = y;
        c.weighty = 1;
        p.add(new JPanel(), c);
    }


    /** Shows a scenario's exploration seed and size in the fields. */
    void exploration(long seed, int transitions) {
        this.seed.setValue(seed);
        this.transitions.setValue(transitions);
    }

    /** The request of these fields for {@code scenario}, written into {@code out}. */
    RunRequest request(String scenario, Path out) {
        return new RunRequest(scenario, out, ((Number) seed.getValue()).longValue(),
                ((Number) transitions.getValue()).intValue(), ((Number) minLeaf.getValue()).intValue(),
                ((Number) maxParents.getValue()).intValue(), (String) score.getSelectedItem());
    }

    private void startRun() {
        RunRequest r;
        try {
            r = request.get();
        } catch (RuntimeException e) {
            errors.show("Run", e.getMessage());
            return;
        }
        run.setEnabled(false);
        cancel.setEnabled(true);
        progress.setIndeterminate(true);
        progress.setString("running " + r.scenario() + " …");
        runStatus.setText("<html>qualmdp " + String.join(" ", r.args()) + "</html>");
        long t0 = System.nanoTime();
        worker = new SwingWorker<>() {
            @Override
            protected Integer doInBackground() throws Exception {
                running = PipelineRun.start(r);
                return running.await(this::publish);
            }

            @Override
            protected void process(List<String> lines) {
                String last = lines.get(lines.size() - 1).replace("\r", "").trim();
                if (!last.isEmpty()) {
                    runStatus.setText("<html>" + escape(last) + "</html>");
                }
                progress.setString(String.format(java.util.Locale.ROOT, "running %s … %.0f s", r.scenario(),
                        (System.nanoTime() - t0) / 1e9));
            }

            @Override
            protected void done() {
                run.setEnabled(true);
                cancel.setEnabled(false);
                progress.setIndeterminate(false);
                if (isCancelled()) {
                    progress.setString("cancelled");
                    runStatus.setText("cancelled");
                    return;
                }
                try {
                    int code = get();
                    if (code == 0) {
                        progress.setValue(progress.getMaximum());
                        progress.setString("done");
                        open.accept(r.out());
                    } else {
                        progress.setString("failed (exit " + code + ")");
                        List<String> out = running.output();
                        errors.show("Run failed", String.join("\n",
                                out.subList(Math.max(0, out.size() - 8), out.size())));
                    }
                } catch (ExecutionException e) {
                    progress.setString("failed");
                    errors.show("Run failed", String.valueOf(e.getCause().getMessage()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        worker.execute();
    }

    private void cancelRun() {
        PipelineRun p = running;
        if (worker != null) {
            worker.cancel(true);
        }
        if (p != null) {
            new Thread(p::cancel, "qualmdp-cancel").start();
        }
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
