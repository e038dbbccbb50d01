package org.robolanes.cli;

import java.io.PrintStream;

import org.apache.log4j.Level;
import org.apache.log4j.Logger;
import org.apache.log4j.PatternLayout;
import org.apache.log4j.WriterAppender;

/**
 * The language server's log: Xtext's warnings and errors on standard error, which editors show as
 * the server's log. The other commands keep log4j silent (log4j.properties); this undoes that while
 * the server runs.
 */
final class ServerLog implements AutoCloseable {

	private final WriterAppender appender;
	private final Level levelBefore;

	private ServerLog(PrintStream err) {
		appender = new WriterAppender(new PatternLayout("robolanes lsp: %p %c{1}: %m%n"), err);
		appender.setThreshold(Level.WARN);
		Logger root = Logger.getRootLogger();
		levelBefore = root.getLevel();
		if (levelBefore == Level.OFF) {
			root.setLevel(Level.WARN);
		}
		root.addAppender(appender);
	}

	static ServerLog to(PrintStream err) {
		return new ServerLog(err);
	}

	@Override
	public void close() {
		Logger root = Logger.getRootLogger();
		root.removeAppender(appender);
		root.setLevel(levelBefore);
	}
}
