package io.github.qualmdp.viewer;

import java.awt.Dimension;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;

import javax.swing.JFrame;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;

/** The viewer's window: a frame around a {@link ViewerPanel} whose problems show as message dialogs. */
public final class ViewerApp {
    private ViewerApp() {
    }

    /**
     * Opens the window (needs a display) and blocks until it is closed.
     *
     * @param runDir   a folder to open, or null
     * @param scenario a scenario to pick when {@code runDir} is null, or null
     */
    public static void showAndWait(Path runDir, String scenario) throws InterruptedException {
        CountDownLatch closed = new CountDownLatch(1);
        SwingUtilities.invokeLater(() -> {
            JFrame f = new JFrame("qualmdp viewer");
            ViewerPanel p = new ViewerPanel((title, msg) -> JOptionPane.showMessageDialog(f, msg, title,
                    JOptionPane.ERROR_MESSAGE));
            f.setContentPane(p);
            f.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
            f.addWindowListener(new java.awt.event.WindowAdapter() {
                @Override
                public void windowClosed(java.awt.event.WindowEvent e) {
                    closed.countDown();
                }
            });
            f.setSize(new Dimension(1180, 930));
            f.setLocationRelativeTo(null);
            f.setVisible(true);
            if (runDir != null) {
                p.open(runDir);
            } else if (scenario != null) {
                p.pick(scenario);
            }
        });
        closed.await();
    }
}
